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

rng: 399561479138116895 7603668493720119835 16698791032584750265 8423216297627112463 16661831504605510141 16032006957490959796 8771242831481055284 1317376422199073258 14430273247238051047 17011030333939388000 5013617563374015571 4181332063377699752 15617437816777513907 4645722554740729674 8571587647625082047 9058668035797508970 9685062667295512157 14047491233822635384 15236885958866338304 3102185474235552650 3907282378555765399 15755209367505991827 4759574196024805880 8195994604607415534 5014056582167124000 4765862293338086029 13848311367367848998 5431165013537099420 15598294236260987681 6320511093388131024 4103641956793394102 7649746087127714845 3969726214571415340 10048743972829237534 17611296514063247073 193498780577446990 10557858586754936399 13278045027832703886 11043511689342045863 17901722905758719745 10357935882035617458 11853122430598325536 5329921278685670410 4533264163912905020 17852566519476026110 53395512377324741 15137053462142905028 9322173022668866544 6304500690936754370 7886823791958339470 8613567544501043739 3785005058471080395 13504709660330603958 45954514507298279 2428077566289262970 1181829472318710941 6245729785643304800 14908493920757761319 15873507973763986340 17776949114116028681 877554996261973371 10349181451515365253 13305811557749970216 4166216481489653858 3715907061579554439 10213403098964988173 11969285952968796293 13529665638772595550 10091796030998625378 14458116392234096687 5820378148055640828 5886952539026649612 4171472029594314943 18206536807569007312 12740623707691240181 12321333557689531056 4467430832348702180 3247201422476407110 5907901463426804005 3496008127510368909 1200810332637733176 7074754878224470069 14299442273595348048 4907826618200808146 5167332897270740566 10126791398774665113 3731297053310642816 6552613404778890966 18230825616294923919 8434770829958428839 11004519081210735221 11739405058984433 4913927342877852128 4469055101038411443 11966272398230658110 2308527871714761181 6100670504014687225 12706170807881890043 5121107818254478777 9271469323446896764 10620808412619664578 3193870380233187307 18131224566930116265 3376011829575456220 888994724414924940 18265179354266539968 6959583447655144277 15012996748413147164 11837406207712858564 16075409073912178119 12489803893407419547 10545405253531263300 17822481445774704677 13073630850981262964 10173741988637023562 1808317421306481771 8293569399356184400 995370140270760845 667161886935362038 10308034416649899676 18413910508407043541 17992052065649161534 9844822173572389111 6916045617409871202 18172391632282314265 7363565223893748604 8877979210034047766 2822113031341651281 6060378986751440496 14821100911514042684 10548310638034784365 5219450585159597694 8589788909309320757 12008495833848859787 12881186055307375673 2232183364678016116 15715582802888940501 14757830291112433675 7479734761836069330 5787924984066020935 17138826649805588852 7782335404509845273 1699629040955951693 3121456504312763111 5345225003963244754 8818095856203309562 12053573387148153813 6577383168649980192 11733413146113437952 14883891194501380128 4689982386361864073 5832662713018274475 15942359228391665375 953244813067536685 15509296970811739199 5937943280251493696 2691267654417250095 15431567127280094039 2102409692646939279 16743125003515613274 16102288321527352186 14904656014509195500 6081961844311595193 15669815662654537653 8039651262752756782 5040706052619786719 10416010865528671857 9479981721977626873 16226806441465524648 15800452367959125233 5572105816151165819 15273445880806935223 546314751189073280 5816848052344418420 13389243289846088536 3668741259275526856 5136626377938976740 6171520559132528577 11652956631915941712 16205518962878956992 4526134790406915146 12081327713198333629 13922295817318745650 4023387681070530174 16551936971180875589 11997496482590563007 11652122352924991794 12128921095749152074 12674259116793590933 8143015839636010341 15573299452046351797 14985537450144295595 15385359562897904138 14771848867114338938 3767108372821520913 10034328188142567298 10040214151660701954 6182871175764084370 4443537920565220959 16287100758434947412 14393835253154338237 4515993727192132922 9597358907061274033 17274470359021691725 15147169471801471185 1799864244900563201 14905229736373043381 4196114226445604159 10356286292737089531 10260474986523774584 8440278115218505659 6654137209995470898 16285013543846226124 9459045790186206205 17107968550391481739 7087515499470370806 6423256029820279532 12264613968531547306 16963660967358849162 16797661378057310030 342664638213456257 13397315966591251674 7566117022550311509 9950980887636763692 240291882451180060 6664634441845236159 13645294248975754006 3318961236900351148 13822160273300939075 666861158712549675 8264268939451986334 1002297727285227537 5072238171662977046 10588959931757651592 4269763204932914926 2834855870000174349 10383944664489549265 15551510445288919299 5607048183360001088 11295144539187022182 8106467851308164930 4164538969548785228 2348206556533215196 15883690056288422245 2290228119160023776 17725439735449511588 6127718899162575536 15424592162156942591 17732667983855874635 6750739015109435014 11029908318775439037 671064643004644161 948038100299173074 764940461894026223 14546893325712443425 15206625966961371727 13249593386379409728 209850953858005891 7274976354489959850 6501051398779230755 8454973927401630846 12220739886483964208 9461259536017692160 6088294982203656707 4545324780016241507 16651732363315361448 10003540595190456712 9210701819108905620 15112114014903033139 13024910004626809487 126152128170747383 9372659804048370334 4247871386927705508 11089371101423297895 3883379968873414788 6224234322162055785 2764622099323887583 12428833780581516963 13167115040307270821 4450481736551363053 3553441356798325364 5623610733269472393 7639244007450055030 2900084793927750959 5423554461698798623 6826325291843468945 17954141462077218830 12765574392572747573 4390129632452156722 17470674228987600836 5028825755236119389 13699032710896095131 5746977277867181412 1447585117802936669 18046450841555591428 6732249901318788819 6200691821078626635 13647338413106765128 1251830133616801684 3676773736450534723 13336678988706533095 13694077337328971261 14948754878360831858 7642314109346803114 10582959002473749085 13797570509037695799 6000353987562765603 13011291668184712878 10108208655928368646 9461714723791964859 7352079009726032176 16496979052650972710 213
next_genome_id: 10100
next_species_id: 189
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 8, 27], [13, 6, 29]]
  splits: [[0, 6, 10], [0, 8, 11], [1, 6, 9], [2, 6, 13], [3, 8, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6504100259324305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1340958582843497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.256758004617462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1254660166083914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2203426341428973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.673845072639361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.947827941281107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.985148954914743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19114174086709468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8017526452920962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9001273780298753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4142688525933539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.589909282797516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9701744324385859, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6904477529315692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.589375523547035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9595898631358357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4263004787240131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9912741716377851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.795281229494003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08539919161486603, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9252683655612589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1936560958200424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7934295007384038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6054412913045495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4682598921064107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14246509748934533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2346168687576626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5933541374343683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4852836564345928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7237088845144681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.46117580821075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.025127145275661802, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5653673747388352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9682529656655396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07068026929365265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7671872576311278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6504100259324305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8222270034721884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3935463969367241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.256758004617462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46554298070281286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47461139459356694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2203426341428973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.673845072639361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5760473924803373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17535786763323655, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.796488542291322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13136856568167832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42505914253457766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13748830419183267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13784710634021052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06225846672933888, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9693320312318947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3654765615741446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10180515433129322, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5013570282204816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.696614276198726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4142688525933539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.059774809732666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8932746923525927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8191935149354096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.014992702242008438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6639297592009368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9595898631358357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4803328543834062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08539919161486603, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7632492825327497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.998184417848303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8876200931242506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0253799656156923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20735419344045702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.148439718616167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7735447852261983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9418048830484866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31772882408271697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6504100259324305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7954362176722702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.153645473940098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09070111044856755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.206767416543504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.673845072639361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.961079910812411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9252683655612589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1936560958200424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08215064908894718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1424035405516026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2823124360468042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8883966517883568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5148089264903704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.956133947859891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014988672371799659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3860466544115406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3099565003786529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.607447681186019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.041155217353337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1151666124740576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1223890856204777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4948433793466505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.5856166526324387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8501839338784338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6753448311883186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2031044974970952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7796489256748869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8040824114684615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3566155419070576, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.142691066248186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6601265835677728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.685464248377224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4072132459556644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1223890856204777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8033678009481466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.750113087155017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.351398893878874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9567366533906031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8938929546683643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.557766032010915, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.66241608835686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5770530634225332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8711791403882609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028188133174953944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.321374182316469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16937387285760497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9949343274551492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19050150471716776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7381404765060828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5486487269728935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.388688042609013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0565623634314827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3093645815799314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.848494479671703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35006122607767176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4088590156763572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.244004139092955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5489998859807935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.113469124348251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7592807089921638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0837417334908985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9418048830484866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13748830419183267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15269319543445503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3654765615741446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40307551467092484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10180515433129322, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4579978079890834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4142688525933539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.315365123092363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014335396812436896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5596492081122686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8383512836845208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1804827751055545, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005092544763939388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9131723724640497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09146123046912424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5254129372338653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.493500000850978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2346945203584951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35561883050360055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06498080126041644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2018560829938973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8876200931242506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9124905785295334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19806241953765963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0467979175781181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038208807183336635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35006122607767176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.350354135804317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9531785701624234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37045110817304683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5653673747388352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5223215936968164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9418048830484866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8222270034721884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4852877864462148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9201582793393942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3654765615741446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506563335138845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8894742992327114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4566926039895517, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7521897443393786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5977137770712884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3124225003560666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6174713977991884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9275096308710309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14892236954028315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8534543828194656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.548968615270713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2625010616310215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2275211759354094, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2280434496499204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.681736861708648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6333710452037301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7912419679495475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.101607748303122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.429481247501731, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.573144184587655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.59758988643333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0493526881222455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9926100826993767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3969482015178478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5346046419476785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1725422984645537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7394387975119538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.101607748303122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5780569960007487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.573144184587655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.797312168767867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8822985321945955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4764031165410136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06036653948364079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8777264551976194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1725422984645537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24990853583489825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7174775616546128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.804274939420221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1742898571189775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9275096308710309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5313263544152138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06986081971991281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8863312531788686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6574076962442583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.548968615270713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2625010616310215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.368714959470363, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2280434496499204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.912842648446591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5331699702358064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.82487521738665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.101607748303122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.149225458322109, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7989582527607367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4356229680902945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04559396745198607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3519663363302428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10568960252875237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.021078335478048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7167910164213998, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.796366982058699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9524618080768992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0343715642638123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8975804617476726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.791959243239393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.242239144263677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5221339218236039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.997708240184458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8087807437307348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2701923349708164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.491405231937761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9275096308710309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5296143869013694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4858834198721943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.670259081849336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0493526881222455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7008615756267114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10568960252875237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23474093428202125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.453001536589833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47438554968565794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37272662920436544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7394387975119538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0698734702076484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16154761042264237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2588385083981293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.548968615270713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2625010616310215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5520055563975677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3958073245849407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.275254855201967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.170676708886771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3115488685016627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3723515719304924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.933182892840217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0493526881222455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4502667010228296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10568960252875237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4566926039895517, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6944706521108828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3383010929781343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.284238725657331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.30680088129572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.212681120063806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35654023384838673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8894742992327114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5260302519807852, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.113944675493374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9033875951171648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8073946088860433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.555707155191932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662918431886991, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5932690552442245, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506563335138845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6848921894027065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.035260710273198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.042179631520497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19555347918596078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8894742992327114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8959120351350065, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8382876046029004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506563335138845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7912419679495475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2860741768570785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8021992805794331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.573144184587655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.59758988643333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.883338554966243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8894742992327114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6892074342790637, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3272651714560515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506563335138845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7936929369260061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9962593923630325, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.011335537080277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.963585939862655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41527295380774065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.55541996608925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4566926039895517, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2280434496499204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7539803054487226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.120619634278905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.429790012163974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1153554706119232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.59758988643333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0493526881222455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4764031165410136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10568960252875237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.302469398512487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.1014140204390985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8827455767229053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8858798406198204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.837313733002006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4085121397475927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.104201330451457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.317875885084255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0819659054399713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27548630309329875, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.578745010901586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1235154141824335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6757793375868314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.100287026640057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4762433333110049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7605645910774363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.2554705121890475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.149284213017568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5738011405821926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5635938170739105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3639016277257534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6511608554315882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.375559820125128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9533710091271639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4762433333110049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6807820944806384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1946249010186194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5738011405821926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9127064545743306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9980048306731697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1201499928240923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7748358049228818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4367211052970903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9044126852558768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7392205636552422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01010813171443091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2688558571863617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7816658096858595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5945053426391653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5821439524336862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.791177117965886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25414851373814296, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4730953364754735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8013395038366773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.062768502398927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701613625840956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.132766506732813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3212594206992381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.2554705121890475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6370968951090046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15378986385411073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0819659054399713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1977852636747333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3442068043537663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.474783562750226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.030000475152949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6153963381154464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10304672080379956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.608366240895052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.375559820125128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.450119654044485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12395338143745949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701613625840956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.816794003759058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4762433333110049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4691530233977725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.2554705121890475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3204389226397638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07146153117148094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8003464600643317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5635938170739105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4038498781365223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.848345759565095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.375559820125128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7275152103623177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11767452578755244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.0156800184674095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07089460352804075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4405412788120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1031377476002167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3380269258772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7974253248797902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1201499928240923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6511608554315882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05368141521920927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3003499457142609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0819659054399713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8276990823414991, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14214837853678497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.545857652134598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.372869227653534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2236429109280147, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8705176111527699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5271449907517067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0227302285012563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7773408207297923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.079407706925205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.564005267365361, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46092863590784744, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27643922974797847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0315861212549708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.669083575603554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2537541508787081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4461493405643537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3106150806324717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7162212996355675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7867591643214555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3129696344581503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.466767923354268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7725019992665945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.1521916057144015, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05367488265103437, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.848345759565095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.149984254687482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9999110133440815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.992326938095789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.016513823507306444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1031377476002167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4580714843209583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1201499928240923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1501301463950256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7251356954663377, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.375559820125128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7535485111847569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701613625840956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4762433333110049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.643617218978046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.2554705121890475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.149284213017568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.905172864600273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.313082287618638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5635938170739105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2763904544770925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6511608554315882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.364159534864266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0004400371401756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9999110133440815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.992326938095789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4085121397475927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20788593353190365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.262147476326233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.848345759565095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9587221038970135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6421976735435546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7428398050426672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7126105797950835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1031377476002167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3380269258772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7477208635271944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0153704885520372, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5612050308251477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7251356954663377, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3471806734813928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.406826894760464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4073521324611864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8516499454601334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6867204621041799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5856353849114215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4610653945941361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1332176156098317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1155683911705294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16326448823082698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6075900819426401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0650850677748553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4048622749799415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6888149625633053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4883895176801856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1587228264159155, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4397450330300068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0237786492054328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18275324064596643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2874966660755436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2402542098945024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1659415047863886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2844854636210212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5334637285264576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5361493009158806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29837210579973567, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6578187006376789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.058451252112772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9219725609785003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4998900386443014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1197811782833615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8945308465279456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8238172179337262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.834442209681233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.638166917044312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.663456703461238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1841706208657383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2748934952508968, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1345353910355767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4376549129831069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47005955266670507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1657546171186333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0649963342175264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.420811369445254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5723547891763566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6132782308921367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.097207550598441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.893417736343432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2772789784429367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8659376423617986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3787724001604067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.108428357935316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5677921449812446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26411993453904237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7070448039346564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14392993867689974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6925313352013704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1140168066517508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.224101015519666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.44774902475975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.567883951535184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2481628003003027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.591427795575347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.731808752383807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3789858535936973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9203588311941748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1934120449737984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01403761015138738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6117767943224264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5476704978554845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24839347330487543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6709667295739488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2723917258028872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7014657698132734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0386503540787984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2149237711334131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29111036143726027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0117319937602187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.238062667956399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1973649056577904, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8350468656415797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9701339849279873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.207511427826084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5542276423764504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5746606184615577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7398925022469105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.006962226513475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5715475360485913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.014286165221464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.439561374016842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2989369094304273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.110052479636427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04085282970169096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0869777101805531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.995632369586917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0970145332838026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.926227242880022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0424808490094586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8986018615444077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.259370704737758, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.417443971774375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49618945686363736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.981359605402993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5301766210229206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3688496320443955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.754987625896172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3224415221450955, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34324943277813924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1921342267960076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3209304352206055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.828067216584541, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6083426096198248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8280386372505822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43757255641116655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6698164444970013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.66141439675889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1495319434209468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3404994020497016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.356339221812091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7689508466815533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7307980537497922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8476908851942553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3977381512398974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.924410446285966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7299335174927686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1844896548204145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0596452675468593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08408846946436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1945910206069152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1535713753253007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.706896046696209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.157172519040551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05330713094163941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6081954919963752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8766147179183648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5741932932927667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19516400081832283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5482974281084796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.639536485751298, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9502505559355188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0490064643702077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0515282247232598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.944171070952649, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1249950901921562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.454853627193938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25170746303280883, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7328501576633284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8655831901010194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4717913639828035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4251745341428244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.986629903803051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9372364535733912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7755815281588916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6073602081022221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.222716699997293, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9963972823561762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8105295730659594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7027807705429592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.690894025069395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6455221933055704, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.0776339832152875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0602874959776116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21850695764264794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0831747633985294, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5287747137496192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3202301200284594, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5335999454269884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.054508096742536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.648471737247919, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8959260542763886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.657094132078814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153261669258097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.301676069526201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6023047206278938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.941190590998393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.090143170267157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.92493954673185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2917829151201463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.893528399602646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.212614625864892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0425933068502573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.842230039051075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7324552741609645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6946269305608299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8092043457273237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0471916383211854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2908156662611925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7413934684037518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.685344319196041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.708181297138037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5137254454060844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5312957219165986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5218075371064026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4439808386524705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.887496176361115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23081316260186158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0253676215453862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.970752678400486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.018137900097326673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9911623231348603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1796979909513143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5169215613130422, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2572840781609342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.315639124686414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7014104669302421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0997310188278822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8412021366414018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8344682988158763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.523681633649843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0399027297606924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0024983092937565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.350833394578623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.216642314206439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1239529431505386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.818950518572684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7836497141554757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3215752556835607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.799525173079035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1869227591906024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.690246360899971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.461336579691798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3058594161349676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4318350360002736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6711128647846795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36999125254828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4630971135637456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26643773569860246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4783746128507844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09426686148118313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16172756146123826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.667294514017217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7402227404051613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0339288221787903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4676246582598056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9027895983291521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4611431718942005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4303619475677487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1931631428072005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6545740593149323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5875525021527794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11649067158130089, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5176834450059933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.730218040967092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.030147641761920974, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5098650875449757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25981625788950813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6137548325684876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.360505948371623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6295544911072535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5088649535037921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1384585566177967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47390539199888115, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.847216948271536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5208216080286526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.303347542246883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8385357416572266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.311314671674327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.888632916113109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38399041878344387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3531502496245813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4804251010087182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20513123659330174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.251201452386612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7317969169171972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4612476870961464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5497789631856163, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.95409861643496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2909928559621413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9168813143913428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.047077894867735615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3925348412975505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7248752787818167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427600000253553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.76213725754905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2284616824568997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7285648968343734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11952330269330103, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35438810278705146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3645606942856667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7998052902253588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9432838576329134, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.905447959740244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2018485865475028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8027886818233885, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.617470755371218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14978479768564998, enabled: true}
species:
  - id: 168
    best_fitness: 10
    last_improved: 90
    created: 89
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.35979007141264385, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.0768805677959942, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.161260364136169, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9128115536316296, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.35200849428429004, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3872722081528455, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.36423763827079014, enabled: true}
  - id: 171
    best_fitness: 10
    last_improved: 96
    created: 93
    members: [10018, 10020, 10021, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10038, 10039, 10040, 10051, 10052, 10053, 10054, 10055, 10056, 10059, 10060, 10061, 10063, 10064, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10077, 10078, 10079, 10081, 10082, 10083, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10093, 10094, 10096, 10097, 10098]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2477799466983654, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.858968593600327, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3195526604656813, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2324009174254167, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8649322696550661, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.911131984885118, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7837396844315039, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3510752809388782, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.816393726026926, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6054259803202593, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.31406137680953805, enabled: true}
  - id: 176
    best_fitness: 10
    last_improved: 96
    created: 95
    members: [10035, 10036, 10037, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050]
    representative:
      id: 9993
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.9985250773128675, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6188297076224438, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.16471682455262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2756132725576124, enabled: true}
  - id: 186
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10057, 10058, 10062, 10067, 10076, 10080, 10084, 10092, 10095, 10099]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 188
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10019, 10022]
    representative:
      id: 10019
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.7521897443393786, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.5977137770712884, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.3124225003560666, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6174713977991884, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9275096308710309, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14892236954028315, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8534543828194656, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.548968615270713, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.2625010616310215, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2275211759354094, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2313141536227563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2128622223122323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23387892908729468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5689998026825622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4318083959989055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5786296883816662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44507508798524986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028631634647599213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7629440675921811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4777529204626384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6022768742547099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9288747865336359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675172953826357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1903943726660664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0425321317147158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3510787501790777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4900142469020419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2550094934306121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6866538743768407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.625082044313881, enabled: true}
history:
  - [0, 0.5600905011598978, 0.005910364707085705, 0.055753680619689217, 0, 76, 3, 6, 20, 0]
  - [1, 2.182703857259223, 0.11568243441456104, 0.3826949782634643, 0, 138, 3, 6, 20, 0]
  - [2, 4.506672385730355, 0.31919146938401194, 0.9294698842123781, 0, 217, 2, 6, 20, 0]
  - [3, 4.506672385730355, 0.2507155887740792, 0.8097661066700628, 0, 331, 3, 6, 20, 0]
  - [4, 7.310582276197691, 0.34501559165638845, 1.1605468906092167, 0, 402, 2, 6, 20, 0]
  - [5, 7.310582276197691, 0.14757522991153707, 0.8624572617220433, 0, 500, 3, 6, 20, 0]
  - [6, 7.310582276197691, 0.1941961480986548, 0.952465580138864, 0, 600, 4, 6, 20, 0]
  - [7, 7.310582276197691, 0.25539361823152773, 0.9657111280238978, 0, 716, 7, 6, 20, 0]
  - [8, 7.310582276197691, 0.38056035407621264, 1.1182778534193205, 0, 816, 4, 6, 20, 0]
  - [9, 7.310582276197691, 0.2997613400414116, 1.0302785397572927, 0, 925, 6, 6, 20, 0]
  - [10, 10, 0.502795384286624, 1.6550672172413752, 0, 1007, 7, 6, 20.01, 0.01]
  - [11, 10, 0.4107861552539404, 1.2868849682986176, 0, 1100, 5, 6, 20, 0]
  - [12, 10, 0.7853397462968766, 1.9895834487901707, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.4463832522458404, 1.3735181709470066, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 0.6470035809480145, 1.8589228982020662, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 0.5968092500944975, 1.6875397211183005, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.9991740925549619, 1.9117105403044399, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 0.8718587194863571, 2.1817384751196713, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 0.8655679126466569, 1.9317504700472006, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.0840939011096686, 2.2943512021772916, 0, 1942, 6, 6, 20, 0]
  - [20, 10, 1.0089936479887855, 2.4577211875294513, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 1.210560978415393, 2.5419779148613513, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 1.6761123725788238, 3.258984236465649, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.358643079998277, 2.8551100277005483, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.234964629432895, 2.7324654954198393, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.370859278917827, 2.9393739713669635, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 1.5689101810298935, 2.966830383043068, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 1.5861474965704803, 2.9969609983308447, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.540672120012392, 3.0428790636639635, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 2.6881482295699897, 3.821171320656492, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.5994963744195385, 3.0360365137402914, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.436325647065038, 3.031789924274471, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.7426553683890307, 3.232986704527485, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.39477063571642, 2.96980785477139, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.116537579469394, 3.6854256784348896, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 2.637822350101093, 4.0273905797326846, 0, 3500, 8, 6, 20.01, 0.01]
  - [36, 10, 2.615770136809947, 4.191525711378813, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.8289723556882616, 3.4725098293851753, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.8737485890975012, 3.274603257339948, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.9422273345279462, 3.5510269193042685, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.1707820502229773, 3.7452127852254864, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 1.9677884940000672, 3.5395633803591995, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.71264509195751, 4.041875642810112, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 2.2466244574023144, 3.7839025138017934, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.3825440856463866, 3.8588227417714065, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 2.62119539612884, 3.8704893173734964, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 2.7382239376163433, 3.897423614022204, 0, 4600, 5, 6, 20, 0]
  - [47, 10, 2.5772087449726, 3.774808129899626, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 2.377883456106468, 3.869224007216365, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 2.6883131277978625, 3.7705677637352717, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.9124824453168165, 3.4183849826606028, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 2.369221552843292, 3.636918787654187, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.2794490190311696, 3.564746970288759, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.9127741442768715, 3.217748567520229, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.9599705598410904, 3.2577569107621667, 0, 5400, 4, 6, 20, 0]
  - [55, 10, 2.579550454279097, 3.6848212453782954, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.712402591961741, 3.3503112343111514, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 1.690354201437552, 3.1447060960746187, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.883788307326926, 3.0433444141319015, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 2.112597613290884, 3.1459661032164665, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.6606658902809457, 2.8510844495017706, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.8807921225317017, 3.4844986656494163, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 2.2504460849340457, 3.336839234991901, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.7594332692310488, 3.2748204346169003, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 2.3272373991846322, 3.6284836170608403, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.3413364803054275, 3.730865164966729, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 2.2915935769789986, 3.6640580002224716, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 2.929733821001802, 3.852207596582499, 0, 6700, 8, 6, 20.01, 0.01]
  - [68, 10, 3.0045504342346465, 4.168324619313905, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.1603161531237327, 3.394555442693389, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 3.0668701579582605, 3.962489119672652, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 2.7667575082835105, 4.148170301403939, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.7279694818027576, 4.008678363053442, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 2.838112104024244, 3.9405949720225295, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 2.8305671264042203, 4.081948712412634, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 2.849703089925392, 3.9907586212782546, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 3.5207347428193363, 4.4194962110088785, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 3.017387789868479, 4.118762577914543, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.126276582620221, 4.067244266451547, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 2.375291319036962, 3.777901579882644, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 2.4227106396403717, 3.7224915378893324, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.2302033679351734, 3.60699109682276, 0, 8100, 6, 6, 20, 0]
  - [82, 10, 1.87738235192477, 3.170549838507558, 0, 8200, 4, 6, 20, 0]
  - [83, 10, 2.356531121987085, 3.6021115055578106, 0, 8300, 5, 6, 20, 0]
  - [84, 10, 2.865667133652577, 3.999638862591884, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 3.2104775772790024, 4.0876935372162055, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.224658309255667, 2.87658380153348, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.2539141466875925, 2.8733886768670933, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 1.574592182649895, 3.0701859914872753, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.491990718613657, 2.771340685274685, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 1.2843198435777052, 2.764041923008346, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 2.772324874338501, 3.7248063521538963, 0, 9100, 6, 6, 20.01, 0.01]
  - [92, 10, 1.8328176784445491, 3.4712635443565536, 0, 9200, 4, 6, 20.01, 0.01]
  - [93, 10, 3.0275253689847075, 4.091145132779265, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 2.933083875311729, 3.955099069291641, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.4668718684682704, 3.6759791390406686, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.7841617959657055, 3.9350788535040637, 0, 9609, 8, 6, 20, 0]
  - [97, 10, 2.52289972317419, 3.699448713004957, 0, 9711, 8, 6, 20, 0]
  - [98, 10, 2.434692807390454, 3.671722076864134, 0, 9814, 7, 6, 20, 0]
  - [99, 10, 3.623982930047321, 4.436501218903747, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 c40f9f5efdc1c6f7
