taugait_checkpoint: 1
generation: 78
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

rng: 16853613245665637464 12733611503948192342 17923990038240575289 1534276512153427943 12179910087401878591 7253828999320116024 4563723520380137016 914224314499965115 2673868196122141681 11750744161538141096 2965180434431812033 3812277797983638278 6137393556000739557 1008604194499658348 10682047473120166303 11593023438209529299 194693706392733639 17598217159209107353 3254566724763847301 7487635860668319423 6490705213630166467 12941969815557138139 8905192667343211685 9994710573309585299 1463256046812230113 16865535583583697188 2980390095827103232 4780284398850749306 6917666831672906811 16033331679447329013 3908474457159157384 4074649279707051104 10451813865780386586 7721797878935531938 5815362510330167030 14419154305627500116 11050744893676538257 1094871256260301788 11784488049266961982 4881511539339735530 1889493155418222442 12680424044407253906 15186015232308563080 5455503631934678673 14204036736235420324 7864149880741706747 17304847828085547111 231050021690421702 13380882469800216463 8139142430221598389 10017931997278868297 11828435027470823267 14826375104696684180 17664116433281309722 6037738261541150505 10824645094655594738 4958031697339647969 10230550420855554205 14674654692866319623 8178904230811767674 9398817299185068363 6854308965534876016 17661724418526235750 15102532592390673825 17226936681887219709 9796439351046532176 13034083309287516282 142385846394489440 9898335488397233942 10944026286712195684 10276399631465976315 16019669074996147519 6675609803311815669 5958082507827557082 12542268531752198870 2605909447764736216 12792849723913905355 16920023713142923806 5149704211901915240 16714116270027720073 4428671011177720231 9310352765122726370 16347560245961504109 7865597273838850548 2126785287299171736 7783873786497807380 17052187888455516956 13643284593625933669 824617313607353070 6763815825565100501 9660382239919619218 17006154788452869751 14616695923219035123 12387432426836116308 6474961614625078884 2348131776375537450 17322034835284742235 8305007004294372860 1536880569302071235 2678482792599452601 16380076248084333538 6602585214947350656 2540235593702407651 12027245867438302988 17934208685851769237 10609975335581600586 3822419373751664516 9710988080281861453 14839882154643284269 17394253689705576800 2074647921197183480 14021012861943755985 12911883029359934633 4487580814503414823 2190210782454405291 4770953124348579589 15089760569025784844 6056742451492059679 14790634568144293634 4070660083725176734 3411298771670395994 9185366719324441139 664617932256393062 6709574664738844171 8412276014142258287 2106450202830209626 2748429552722688765 14099234133680544368 1683350554496104318 2370149183039081804 10437106482121068245 344394389315093156 16883596492403924777 1691980499012697519 17027970199545396589 9102888354294002454 5718225069237167645 14181574426111923528 7970388448418234940 2916850861285309956 3653341094239056167 1687000019031350327 17027266231239732035 16571335656193413359 7197855888135448252 8302904363776656144 6808904098925330035 18333127278573890020 1289572694853269006 9259257535760471914 9351067632214425660 1864455548953798358 12862243302357391578 6678607107691116596 17039323077998249150 12212181419849577749 5152368138057961083 11933100502361016399 4001150537346189620 4889012384547567186 5119662554750473922 14652391193943136794 1884410610950983224 8480460808479640906 17687223085867334506 13612423900932940320 5510052929299999174 1666556514968499184 7278298478308584301 652992339848693976 4584399663193014966 15331930305904833013 16930083893263531804 5303418310091129985 15874603439148694724 473824245804677421 10617306356525172010 15534157759166409575 3750623243785954935 8792825828883430906 8031208692839627434 8634498522977910779 14334232250632838374 673160802897225069 1097292146017695132 16665521040444969476 9497224509045872870 4552721910311630937 15257663179859861361 7027232455681132723 17226068191179823594 10566561563714294897 17020388197251357014 6855038435867952510 14742115440620854094 14667527619437908752 14238000441237859754 7531738201143380677 9620588821601343878 16428806716495996819 4339834937011510511 13057874338360780867 146815206643464859 4960826471864755763 9826701712009690156 3109319959371933256 4498542562476520740 5914682120311851737 9714093048639147771 3098805401820412668 2451483953323378077 8840122426975453015 5960836219984508705 7475309254756256402 12829930657537772027 9764764767076196549 1938113261348082387 14814446573903449297 8468439407489801094 116520828013382001 86596406604847487 8546734109373480071 828734837039007227 89787183528407920 16019138730497340979 7339507583429024194 12213592226713157014 15973678580243806854 5103803258386209530 11204359113239187881 1030704590649786814 8341285528390613722 17166333981793643095 7181885722236260512 15752867159675800000 5234149296641286292 5399506535650029334 1840070855616192920 17074757690034936596 1335651125205360555 445183395728347806 12424339586509556257 838490715720329845 10109195605643783227 15704800651733634404 18246777219553911039 16462766438857525002 12812909961311178471 8331310105175057937 3167946038591950218 6372490650600662417 11190081505934441012 16321026712346323419 14187138088997491559 9328576838651027423 14047414254284277590 1485513930599858704 618310000323967834 6078287660563283914 17652184171687440809 11821280087624630252 3953648690399983934 6003694927042961720 6638531701386532456 3459499703559167218 2568256631906104076 521844454975400761 3734757860437557286 6380350688857063097 12457014615137986635 13398093824868268279 13166391919558765976 2933886907488449357 17983791242271448770 5448351540848226402 10127507170632399897 14067697481336263229 4661928110100384706 5070928876156074660 5015478213999898032 5654321004296242297 6892202243008182741 17523618219478660739 1155055949186656470 1605574747783861483 16115679833803712150 11491705360400494010 15140419611020070279 11295845234267632614 6051570428021715743 8874719133241500832 7388109168768824546 10310351668850478624 8800411111760767866 17890884401152646041 325735002173023052 17312114974555678880 2314478049196657216 16080427717912789295 8280683574810753342 2110359154068336808 5367554288492526043 10984488808506173011 18355541810752711300 16066173668902895104 14761508312135491709 15624483480494689720 10327345487902252090 15093901240896383194 2020186072826319553 17430371302782303104 13708590567147540281 35
next_genome_id: 7900
next_species_id: 156
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 12, 26], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 5, 27], [13, 8, 29]]
  splits: [[0, 7, 11], [1, 5, 9], [2, 8, 13], [4, 5, 12], [4, 8, 10]]
genomes:
  - id: 7800
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7801
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4230546115543428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8829753637384783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9640837963927416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8469631879184358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.029931071702297196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49869758905835515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7802
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9918999238491482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05865729632979222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4931464165043481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5523101978578686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9762571839531538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03510799258867575, enabled: true}
  - id: 7803
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.170628899075577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30367987959016607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7459961612072037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9014180455666563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0455184711948633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9008963388609914, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1316488955061759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5420319381618285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7804
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.996534358872895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36080987106342727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.000643939102384028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9592032191380011, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.84799154010347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6304474577344634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39079055919155103, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5048404453066196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5711955266438475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0432739881357031, enabled: true}
  - id: 7805
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.351053197664579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.256552203994955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2766001715028903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.937352128433123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.398898038517415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44360534920772365, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1915261260243062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7806
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2995679908103157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2814842727750052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5769019593305256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09193236252499604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2131703922641766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5048404453066196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.67776793920385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7807
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8878460750208297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15801900295393623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5418657030770796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5618274517209283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26510012625371926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6913030492169162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0811747877066897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.266915375425841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02119123904653808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6019393980352454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1706592710751378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5382313355538835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1161305541962017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.09263167991358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12031809629059198, enabled: true}
  - id: 7808
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24123333376808687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8130795447225163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18109470310651823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.10224394172728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5465933448107432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3813509944193157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0404440557404997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5167360704661328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0841676033113619, enabled: true}
  - id: 7809
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6544500765824806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2183478616171566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4252318569282928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9702741320401045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.007140404676961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8690832228074377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3419373150760892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5934049767352814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5748815180431491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.150577973827921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7810
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.224549187272597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4339061483595517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6189485601542692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9673669670063547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4252318569282928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9873722354135606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941699390273937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6260839850784484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8886777553237644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4927830810455855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.057561391862264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05090072076120116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6663033825789149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5748815180431491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9207660329940746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7811
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.589745107439088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22647780639691983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9273949800096328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10334470402747647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09193236252499604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.717623438718429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.283231799637794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6193657565766499, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5675959034108718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560439506473799, enabled: true}
  - id: 7812
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5033503755691744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6502805006050765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17852322048052122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4893508820326935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2106708320354369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10334470402747647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06049321032058025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7756251587412943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5675959034108718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6183728365283601, enabled: true}
  - id: 7813
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8254642168787942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.733545793708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.552519011573376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08557016639468407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2556488420547817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5583698264673012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9159198004534148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4338617902416477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5144861335894977, enabled: true}
  - id: 7814
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.024413736277772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11518389117783617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0161628365458653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.749105788222956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.476739193881588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2310595536883062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6462791027960284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7815
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9658647598902625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22446417981262717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9774157469202189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.256053626174718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197809653152326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8270078710909168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09193236252499604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0094474798561377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38847066836318955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7638776673343045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34550827818615104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7816
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6275545906084545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39015691814851505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.239275703687227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018858739679849, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8327378226276183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7378158903137688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07609787690187744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5047452116701612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7817
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4230546115543428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5840168494766633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9640837963927416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4839383356098728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5973761196229901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6591272005511046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5711955266438475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7818
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2061246103338186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4569612735638844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8130795447225163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09840088255787777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.195268937877962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.699278983327928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6554319243969959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17762103875739976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6153000427677306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5382313355538835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3233916244577237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5934049767352814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662260639798257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.670954633719526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0841676033113619, enabled: true}
  - id: 7819
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6576571611418288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.069749942255167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.643447786716347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22030503040571392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3813509944193157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4257413881000888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7756251587412943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7821150238194533, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.193758060834304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662260639798257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.536622522488757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0841676033113619, enabled: true}
  - id: 7820
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6371880829536365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5009005851609776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3267712427982554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.509306075320836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35049779585599844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6397069521574519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1430050170131922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6908663976646964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5211115813042042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7541741579044734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0513071667830887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.051913754029459414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9159198004534148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0411813542545088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5144861335894977, enabled: true}
  - id: 7821
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.996534358872895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18502980513475198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9757477930231945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4143495760184066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1400751866936005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4839383356098728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8858099703388743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0992269438991702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4970196079958598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0513071667830887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.762489614146368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7822
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8137490034443706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8549622706903048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120118827569277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0808871794404421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2972990427727726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000051443809928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.016772311975393264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6726855132348428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5025023018306225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3422515460849276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7823
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2939551771895339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4755757234247042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4398106561506486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7824
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5341648687263483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8726948328092092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231590233817474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359236110754198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3612076855380507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.280580944713282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34909490719051406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8270078710909168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2799244792447413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1703350400004768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8344435770754212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17995284277532558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8736297405558052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18372324914414118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5559507153959202, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7825
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2897888529566397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2478372237458797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.789066390115406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8763804703817522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9087971653297269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04070215571863561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.98503993892206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.835736765140777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08960587795803021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.458036543544417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9994214093135982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7826
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8987333909100808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22491664359433294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.963669456874259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9159198004534148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.123623800237195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7827
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8895040992649722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9802494418427852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9911475701357613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7450175988837613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8360625894556962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2057149588759542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.150577973827921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7828
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06192141660688377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0663554140545344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8469631879184358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9941699390273937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9135888602457722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5934049767352814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.927055436252327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.150577973827921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7829
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9273949800096328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09193236252499604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8344435770754212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18372324914414118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4549098524724222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1563322094534922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7830
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35177016715820897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11998668082456232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1451126182043534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8879059769478874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6554319243969959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22675371540141986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5272998265161735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8858148201494997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.052763899835321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5382313355538835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2668173326405219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9677867452993678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7736476386723106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0572005320965427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1721419396247117, enabled: true}
  - id: 7831
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.550987345925746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17359483827860941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.744131238396654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2502401263054832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.19473874207703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7578060524960362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44305355887652365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9207660329940746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7173345350322411, enabled: true}
  - id: 7832
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4831503727279879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.021654084811424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7672648725237883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.046989438487188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32930107906909867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.611661484488013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9159198004534148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5607199085909838, enabled: true}
  - id: 7833
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44645119974693664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.709164294940977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8469631879184358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3529534213879287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0638134044087802, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9320137236628206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4132137387625347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2580557767455225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.669928794506094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6288827564867095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.486416139087407, enabled: true}
  - id: 7834
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.287476359436771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7018858739679849, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.599226959062313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20054871100185512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.269383720544842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5720947355429704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8120620462946846, enabled: true}
  - id: 7835
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.218016544306688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2766001715028903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998946765159445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.839053069240281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08960587795803021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4382614083292158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7836
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.619464291518137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3283356428975249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5749592189306189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5796206319883406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0581321245802442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9618848494006913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8420795615877233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3290736564206096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7378380075042406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49734142298529316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6942372617579187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2556604646531317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7171528159141782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7834478559575349, enabled: true}
  - id: 7838
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4675418415486038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3115262541082888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6945694092796577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.652215150773041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8533439975028512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18115740315986706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.551093733104354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2450845257241154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42659288964174963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6929762787780753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7839
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9658647598902625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11998668082456232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1451126182043534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2824999981368217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6913030492169162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6554319243969959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22675371540141986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.869929160808286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9964933724372225, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5203777176965771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21266702293511086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2668173326405219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.283248113814048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5361342571156135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1721419396247117, enabled: true}
  - id: 7840
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14672395979132052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26990700241128496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7726484066267574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9481274509232274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1612729474802808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3977071782266745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8636494795030625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8696206889506438, enabled: true}
  - id: 7841
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6291043780638563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4888293896049748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.024413736277772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7394504597266414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6913030492169162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0161628365458653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4672844914110742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9460063146714925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0102942284201293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1721419396247117, enabled: true}
  - id: 7842
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.498851248577449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5033503755691744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1727689768824832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5414644680567846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.870724596596256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5068913750140656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6470412410422681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7032795245300341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06049321032058025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6005405015499443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.283231799637794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7246852998605109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5675959034108718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560439506473799, enabled: true}
  - id: 7843
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6711898460901051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8942898190835618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0231018258501332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.602895337752801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3297646694059586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6921925017852438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3300128806265106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.285145106200182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7038073933258042, enabled: true}
  - id: 7844
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8618510756241164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1116168387926555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9308008015378921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7824839391410632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6531136445465451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4168861781486629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4257413881000888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.151261910918274, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7756251587412943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3049732151174966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5923604890886329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7845
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9658647598902625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4094980575788143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359236110754198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3612076855380507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2726840631432994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197809653152326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9424290015407051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6746203658969327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.658750282607391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0024272784114243162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5048404453066196, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25267952516953907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2410555341883577, enabled: true}
  - id: 7846
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4872815907150332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4437743721618878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7495488210330936, enabled: true}
  - id: 7847
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.788204726008207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09263781058577114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9497630345242292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24247977273182397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004042225206232028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6260839850784484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2982590267243553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44305355887652365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7173345350322411, enabled: true}
  - id: 7848
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.996534358872895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22291569581511284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359236110754198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7889699503076044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0103125699428637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197809653152326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36144997959619096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5211115813042042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35869392495612673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5890601825800428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3577080197104767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6591272005511046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5559507153959202, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5711955266438475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04487339299216833, enabled: true}
  - id: 7849
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7191467754861913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3378238169182655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08557016639468407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.506238268401648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8843898120958968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2570514364928238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5144861335894977, enabled: true}
  - id: 7850
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9658647598902625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11998668082456232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4610680833540772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6034702796781045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9246819467919623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998946765159445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.869929160808286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1706592710751378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.004225223105616016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2668173326405219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5443071939166529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1086132790846803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1721419396247117, enabled: true}
  - id: 7851
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10533110630034281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5840168494766633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18633559791560228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2225016629576904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1430050170131922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0968912792803549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.098733731091403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9416425250120929, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.127315743594051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6907285497010145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6560439506473799, enabled: true}
  - id: 7852
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7699416593115571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13252956904000723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09666377666813819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5694016638998691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9273949800096328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.160482860459722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06649689219020266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07609787690187744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.283393965164107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7902063554068354, enabled: true}
  - id: 7853
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9210930391792049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7912280407097477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.568356926036275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6576085170786516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2790485036967236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7854
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0888295613586196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2740086586959707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.947152551974377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2549376683969116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7855
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8895139388018467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.651791076951387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5012269431247456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5840431492981578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2106708320354369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6630039889805204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7512429737968174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8344435770754212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18559061816581157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4549098524724222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7856
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37814150872320157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5837059209546835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1530289213045537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5961499221364233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43687238440195897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4424425150923186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6432635945193936, enabled: true}
  - id: 7857
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7897237435692253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09585289470297162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9918999238491482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8595073410677444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37035594815502654, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5186988860577226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2803419794228772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.782068062642271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7858
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.228365646697767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9803417961103693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1192309427049335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15343616663949422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4548396312619731, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8021096188108445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3577073933512889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5315685144862528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5934049767352814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0841676033113619, enabled: true}
  - id: 7859
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9658647598902625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1451126182043534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.164742885281547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6913030492169162, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0965723857116343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.869929160808286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8858148201494997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16063906054420168, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9677867452993678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2586065803080305, enabled: true}
  - id: 7860
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6502805006050765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.870724596596256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06049321032058025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9256251809416953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.283231799637794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9314659857698648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6468318220317855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2129911423084232, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7834478559575349, enabled: true}
  - id: 7861
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15864573511198699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15179209303781574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36197914528154684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09517124894257512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7834478559575349, enabled: true}
  - id: 7862
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0242139529989176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8464214520665427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13387040061524477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9640837963927416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8469631879184358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.216328434319597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8665686119286556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.41339785529095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13425097691667087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17801255568675217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45026599602104467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34508370942156263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7863
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04289435099963465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9918999238491482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1034539646651418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3234031913858217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.284701148505665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6405809079467781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7864
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.072593162614056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6189485601542692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9330792147301095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5604575967440888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8220144861206186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3126413458965128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.191454256449286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17126424543150093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22504534997387382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2956017391522102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3920945323980227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2520374055428847, enabled: true}
  - id: 7865
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.996534358872895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5840168494766633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5803944867145914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5837059209546835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5304732346998202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8447541524189495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5211115813042042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6591272005511046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5711955266438475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5000389027143608, enabled: true}
  - id: 7866
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.230518291806313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8802716681238922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6161549826456797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9351908889250073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2799244792447413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0553345959656313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3348167419575856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7867
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4258792625967711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9481473332237687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5837059209546835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2891838600636514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8062504613512775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7834478559575349, enabled: true}
  - id: 7868
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265994613811258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1730133710538201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33940363081626945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6765197588287702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1061614337551082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1104910631725378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.594458656643768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06973837733465826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3076897350919513, enabled: true}
  - id: 7869
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3756809086153983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23143258897267516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.268179541354109, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08817851724469561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3446751411440544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8815606083428931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4642536175934837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4216807468075614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8341231743605284, enabled: true}
  - id: 7870
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.996534358872895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36080987106342727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7040573483961061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5840168494766633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.378256706548694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4839383356098728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9854309586216901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1138483625419921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2725456384376663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5211115813042042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9716927888724922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1067271510234986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6591272005511046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6907285497010145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6717348051540295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4344929139487551, enabled: true}
  - id: 7871
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7770295300421675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6183183937710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.498494520941185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13387040061524477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4836628439943946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.530803810857053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5142972109754138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7780659036399528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6735601811206229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5475315494784329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.842809739297762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6020564760629605, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8989392400181024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1443056476520514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12031809629059198, enabled: true}
  - id: 7872
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.279853228680798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27101089404521406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1120183180444894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6928194528463006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2147492598041532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.155372195262798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4271803042599668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11608729043270061, enabled: true}
  - id: 7873
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5411725130724039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.024413736277772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1527704466134177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0573167049518533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9619691782719615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.083758826483695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0038161091922224444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6394643593360732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5181059602039557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7874
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2124655165986495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7068715441325208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6565769792143419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7174887290348866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0785277155461876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3303515525653182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0502777646246495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2256249897653826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.910826458114227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1791553991446908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24041613124723504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1739518364396095, enabled: true}
  - id: 7875
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5911071412578381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13387040061524477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.104774580665865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.216328434319597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10741405063398674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09193236252499604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5475315494784329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2888327518891055, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31950249563072186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12031809629059198, enabled: true}
  - id: 7876
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2966663564479495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05581525908405878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21200997542075878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3477330287569812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21986821275828317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5116644221447753, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4518537738685686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.76908229970181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34508370942156263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7877
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6435055869685052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.680228252801967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09693812959958659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5033822168707616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7878
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8446660322925261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.932685811713744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.686393109376425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1104985386200745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27404848503206475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.460410507658147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7570059426077129, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7047542641329776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1855662244948853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34508370942156263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20431472926984307, enabled: true}
  - id: 7879
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4230546115543428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5567966011096128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9640837963927416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4839383356098728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1430050170131922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6149692294650029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5044517427736652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5713855823852798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14925571457630843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925167620920572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6907285497010145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34508370942156263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04487339299216833, enabled: true}
  - id: 7880
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3552057344037003, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16622832208349736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.642492005839827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7616157070246001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0754865952211436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1243868255069498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08557016639468407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9169653596200413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5179826048445961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7135105050775783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6158821826067982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3220807883720163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3053316600802487, enabled: true}
  - id: 7881
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.304665938935049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2621024352163866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13736553421235992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4257413881000888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7756251587412943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7996829325219588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35872865951298494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
  - id: 7882
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6939478171912307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.59274528905747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.709819631862877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.678288131829969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2600349416903625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4307269116691634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5172090780896135, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7883
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.075543812368451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8254977286727256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.302641805768235, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3638578815156888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1420345345154228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.847052373950128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2106708320354369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.691599334111897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07183968588964684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2310595536883062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4117316401331486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0658175321880288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8809362240483665, enabled: true}
  - id: 7884
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.746766985719888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20861813106396626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8797046053175719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17626103395998274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9273949800096328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.250714244619962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0267315134319845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.137921303511179, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0615054772775188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6714904247738236, enabled: true}
  - id: 7885
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3432949938764014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11998668082456232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1451126182043534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9172003891506406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5068786266305433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6554319243969959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22675371540141986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.869929160808286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8858148201494997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9856063983218448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8212319044786149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.172446137551755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9677867452993678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3520699911659964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2779206742280167, enabled: true}
  - id: 7886
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5547348894359305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.879645269061566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5542157967676395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1039220706218642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2051958826612506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3977033535664409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2238161389278153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07159695416636261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9582233895609406, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18372324914414118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0690248576221195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2088821960173706, enabled: true}
  - id: 7887
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.482668716172779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.244768051778501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7803904247465699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5465933448107432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6554319243969959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22675371540141986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8858148201494997, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13507359534313246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04448364255978669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5167360704661328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9677867452993678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662260639798257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7216612488562455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1721419396247117, enabled: true}
  - id: 7888
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.771396958221326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4273566594333493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4252318569282928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2026791749024892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7741113858228788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36483373691558263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3194262954739457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4932659799105141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1639750618598557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7889
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6865677781552093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.788204726008207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6189485601542692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9497630345242292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27404848503206475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.744131238396654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06489274805355127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2502401263054832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8767975304501656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4927830810455855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2664727318105633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0504282172601374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8348846727329151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22411245732475016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9207660329940746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7173345350322411, enabled: true}
  - id: 7890
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9857435649363038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5822768484199403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8130795447225163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7400021937871721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5465933448107432, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3813509944193157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9306898369811317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7975302404212751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5970810060173459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.712613950764378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5167360704661328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2979456208146104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662260639798257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0841676033113619, enabled: true}
  - id: 7891
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5949008058525034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9243771705829267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8964468510409507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359236110754198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27404848503206475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.744131238396654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8197809653152326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8270078710909168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2799244792447413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2664727318105633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3176236259660551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8736297405558052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9677867452993678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22411245732475016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2237449413804249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6365099276059991, enabled: true}
  - id: 7892
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.53466708802972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9026553842743599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.945022614389963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1074437521530074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8430213355565797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5938916081467578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8344435770754212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09554286421457137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2978566514632974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.955496048820178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.449604034937419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7893
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6620543293062222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8130795447225163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.070308186672302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7809857165363677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3813509944193157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.614698530111013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5260038111543826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7999824469093572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034116526521634216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5167360704661328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5934049767352814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5662260639798257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.293415514697267, enabled: true}
  - id: 7894
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6865677781552093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5033503755691744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.190679918246917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9497630345242292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610915905343598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7031032021565193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16548597348986624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292345813543518, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.325366389672829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5982811303766623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39440314506967716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1492869307893776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.127315743594051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5675959034108718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7137656073920509, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0599873234536294, enabled: true}
  - id: 7895
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7910396665903473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15116078298045077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.201391300497799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18246499166478447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6739048979701121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9255114307662848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4257413881000888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.61896367283335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9153637804210828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.117175433783093, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9574871879011735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7996829325219588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2144080257925387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7896
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.618436549605739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3608943409208693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.430115173641227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5526978454196274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6711783086288607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7543676866850816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3715026235498526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06622722679902537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.03240195498748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1248841368562037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
  - id: 7897
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5204519402335204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23918746162234142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0044703296009723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.72410603752596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735079147973195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4427383015795168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9229531976274812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4335891691832062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6605145911288266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5900701271974973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11808177896373329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7898
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0242139529989176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08587102801791467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31817375767828016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9481301347329574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3936526380155023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.199181509473669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.275764597428445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24391329356781244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6282403866224657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27444332160656404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
  - id: 7899
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2716458266558677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04873835866077837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8553191786244755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8345921039602526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998946765159445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17873110877011755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6987784407840989, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.594797578455862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08960587795803021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3909810801421252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.137393770237632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
species:
  - id: 1
    best_fitness: 1.0124278957322732
    last_improved: 73
    created: 0
    members: [7800, 7801, 7802, 7803, 7804, 7805, 7806, 7807, 7808, 7809, 7810, 7811, 7812, 7813, 7814, 7815, 7816, 7817, 7818, 7819, 7820, 7821, 7822, 7823, 7824, 7825, 7826, 7827, 7828, 7829, 7830, 7831, 7832, 7833, 7834, 7835, 7836, 7837, 7839, 7840, 7841, 7842, 7843, 7844, 7845, 7846, 7847, 7848, 7849, 7850, 7851, 7852, 7853, 7854, 7855, 7856, 7857, 7858, 7859, 7860, 7861, 7862, 7863, 7864, 7865, 7866, 7867, 7868, 7869, 7870, 7871, 7872, 7873, 7874, 7875, 7876, 7877, 7878, 7879, 7880, 7881, 7882, 7883, 7884, 7885, 7886, 7887, 7888, 7889, 7890, 7891, 7892, 7893, 7894, 7895, 7896, 7897, 7898, 7899]
    representative:
      id: 7796
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5033503755691744, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6502805006050765, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.870724596596256, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2988549550113595, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.179291465550901, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.10334470402747647, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.06049321032058025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2980363545623503, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.4587624473067944, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.283231799637794, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.127315743594051, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5675959034108718, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6560439506473799, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 78
    created: 78
    members: [7838]
    representative:
      id: 7838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4675418415486038, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.5850435408574612, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.02724294507823162, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.512411611558721, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3115262541082888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0242770699877124, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.6945694092796577, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5362575222126673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.652215150773041, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8533439975028512, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.18115740315986706, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.24013981232114495, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.551093733104354, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2450845257241154, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42659288964174963, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6929762787780753, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8120162412041162, enabled: true}
champion:
  fitness: 1.0124278957322732
  generation: 73
  genome:
    id: 7366
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
history:
  - [0, 0, 0, 0, 0, 0, 3, 6, 20, 0]
  - [1, 0, 0, 0, 0, 100, 6, 6, 20, 0]
  - [2, 0, 0, 0, 0, 200, 7, 6, 20, 0]
  - [3, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795518e-44, 0, 333, 7, 6, 20, 0]
  - [4, 1.4457301018579312e-43, 1.445730101857931e-45, 1.4384832887955185e-44, 0, 415, 8, 6, 20, 0]
  - [5, 1.4457301018579312e-43, 1.445730101857931e-45, 1.438483288795519e-44, 0, 500, 9, 6, 20, 0]
  - [6, 0.4653638036933314, 0.004653638036933314, 0.0463031138359016, 0, 696, 10, 6, 20, 0]
  - [7, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 700, 2, 6, 20, 0]
  - [8, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 800, 4, 6, 20.01, 0.01]
  - [9, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 900, 4, 6, 20, 0.07]
  - [10, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1000, 2, 6, 19.91, 0.02]
  - [11, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1100, 3, 6, 19.67, 0]
  - [12, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1200, 5, 6, 19.71, 0]
  - [13, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1300, 12, 6, 19.64, 0]
  - [14, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1400, 7, 6, 19.53, 0]
  - [15, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1500, 1, 6, 19.46, 0]
  - [16, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1600, 4, 6, 19.49, 0]
  - [17, 0.4653638036933314, 0.009307276073866628, 0.06515093251706632, 0, 1700, 4, 6, 19.52, 0]
  - [18, 0.4653638036933314, 0.009307276073866628, 0.06515093251706638, 0, 1800, 4, 6, 19.59, 0]
  - [19, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 1900, 7, 6, 19.62, 0]
  - [20, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2000, 5, 6, 19.45, 0]
  - [21, 0.4653638036933314, 0.004653638036944218, 0.04630311383590056, 0, 2100, 8, 6, 19.38, 0]
  - [22, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2200, 8, 6, 19.45, 0]
  - [23, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2300, 5, 6, 19.43, 0]
  - [24, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2400, 5, 6, 19.47, 0]
  - [25, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2500, 4, 6, 19.53, 0]
  - [26, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2600, 6, 6, 19.57, 0]
  - [27, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2700, 7, 6, 19.42, 0]
  - [28, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2800, 7, 6, 19.36, 0]
  - [29, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 2900, 6, 6, 19.34, 0]
  - [30, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3000, 8, 6, 19.33, 0]
  - [31, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3100, 8, 6, 19.29, 0]
  - [32, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3200, 5, 6, 19.25, 0.01]
  - [33, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3300, 4, 6, 19.3, 0]
  - [34, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3400, 1, 6, 19.37, 0.01]
  - [35, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3500, 3, 6, 19.36, 0]
  - [36, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3600, 8, 6, 19.24, 0]
  - [37, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3700, 6, 6, 19.39, 0]
  - [38, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3800, 7, 6, 19.35, 0]
  - [39, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 3900, 7, 6, 19.29, 0]
  - [40, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4000, 6, 6, 19.3, 0]
  - [41, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4100, 9, 6, 19.35, 0]
  - [42, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4200, 5, 6, 19.4, 0]
  - [43, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4300, 6, 6, 19.48, 0]
  - [44, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4400, 8, 6, 19.37, 0]
  - [45, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4500, 4, 6, 19.57, 0]
  - [46, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4600, 4, 6, 19.56, 0]
  - [47, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4700, 9, 6, 19.76, 0.01]
  - [48, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4800, 4, 6, 19.63, 0]
  - [49, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 4900, 3, 6, 19.69, 0]
  - [50, 0.4653638036933314, 0.0046536380369340356, 0.04630311383590141, 0, 5000, 2, 6, 19.61, 0.01]
  - [51, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5100, 7, 6, 19.61, 0]
  - [52, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5200, 5, 6, 19.99, 0]
  - [53, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5300, 6, 6, 20, 0]
  - [54, 0.4653638036933314, 0.004653638036933314, 0.046303113835901556, 0, 5400, 7, 6, 20, 0]
  - [55, 0.4653638036933314, 0.004653639843993199, 0.04630311365428886, 0, 5500, 11, 6, 20, 0]
  - [56, 0.8976594302798769, 0.013630232339732085, 0.1001887019176719, 0, 5626, 6, 6, 20, 0]
  - [57, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5700, 12, 6, 20, 0]
  - [58, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5800, 3, 6, 20, 0]
  - [59, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 5900, 4, 6, 20, 0]
  - [60, 0.8976594302798769, 0.008976600488045768, 0.0893159849712569, 0, 6000, 5, 6, 20, 0]
  - [61, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6100, 1, 6, 20, 0]
  - [62, 0.8976594302798769, 0.008976594319992572, 0.0893159855911481, 0, 6200, 7, 6, 20, 0]
  - [63, 0.8976594302798769, 0.008977045328599227, 0.08931594036555476, 0, 6300, 7, 6, 20, 0]
  - [64, 0.8976594302798769, 0.01169118062358718, 0.0930491198917632, 0, 6400, 5, 6, 20, 0]
  - [65, 0.8976594302798769, 0.008977061110931477, 0.08931593879725175, 0, 6500, 5, 6, 20, 0]
  - [66, 0.8976594302798769, 0.008976594311269947, 0.08931598559202507, 0, 6600, 6, 6, 20, 0]
  - [67, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 6700, 10, 6, 20, 0]
  - [68, 0.8976594302798769, 0.008976594302798777, 0.08931598559287637, 0, 6800, 10, 6, 20, 0]
  - [69, 0.8976594302798769, 0.011337672681000738, 0.09212410551361519, 0, 6900, 10, 6, 20, 0]
  - [70, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7000, 10, 6, 20, 0]
  - [71, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7100, 7, 6, 20, 0]
  - [72, 0.8976594302798769, 0.00897659430279877, 0.08931598559287637, 0, 7200, 5, 6, 20, 0]
  - [73, 1.0124278957322732, 0.0191008732601215, 0.13395216910887822, 0, 7366, 4, 6, 20, 0]
  - [74, 1.0124278957322732, 0.010124278957322732, 0.10073530372299076, 0, 7400, 6, 6, 20, 0]
  - [75, 1.0124278957322732, 0.016938280850230823, 0.12085635797115057, 0, 7500, 7, 6, 20, 0]
  - [76, 1.0124278957322732, 0.010124509667446017, 0.10073528056169138, 0, 7600, 1, 6, 20.01, 0.01]
  - [77, 1.0124278957322732, 0.010124340485531166, 0.1007352975410328, 0, 7700, 2, 6, 20, 0]
# checksum fnv1a64 ab968960e000127f
