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

rng: 2438679285824135733 3472390459403741079 5099336110496587447 191067237630123194 11366816753892382736 2150845559215556852 17312679314633519012 15294435550600175237 11743265502078267962 4345487689901153690 16592622532754630650 13447189792863318904 2328627325572600299 16230704061260461554 6298595571049962885 11297479257839789496 12917182055001614841 13163881464342067489 11364522320760986486 1831087404399072360 15398147410996194461 12600178808122813917 50132866506197529 723247076916099480 17149775784312286155 15505729975001791719 6756114071017830952 9705681119117258823 1349428894970281431 9140288067355044120 9271142183898835539 695780024754971547 5045753520984206061 2727972981883200308 1444442855616113438 15411415482588755645 17918246881598468437 6195257693887798657 16221744087051672658 9643976723773693646 12002082377771146142 3720617248740638507 18273884133427661825 8181023106457838627 2561484723435390995 10155255961898101794 14134310240241052006 2484790502529095224 7035393567472056649 4579294324885106978 16977481024952333522 1934846232625474885 7047267592952221817 14625721394731968282 7668203106549861045 2778135292227501428 1149027343674629125 6481411425888160 10889415355757137882 15422027144940048438 7351089882637992034 5968118813536075248 6182325289495391996 13145783981315653805 9549431601593750040 239256065094049911 16378538908889335295 7935928601014324837 14474740260958446337 14777559220975176352 16120035157465677600 7807114552340781498 3723503268709116446 13281770702668513720 12745365079038740479 2045068448203869792 4614181243557107750 15598471462074555915 11626028220494791256 6913875196485722905 17351526092491084570 14119385944249940804 3061907290980596295 7858457683746997231 3786374767007196559 11520438484176369270 18246231661243310794 301716222360910496 1931642788944325370 824209776277391491 4071559131902920084 14882327656169720870 8622090779092939004 14541678282200304171 5672258825957167746 7103362765699281519 11773664026490678127 9927121237696318037 9691339708840903589 12600420856546990868 10988789646429625288 171674493867857727 17478406224151655363 15709683283934368221 4281987255877775204 5987355501086672534 4957839303884893466 6253058218376281890 15261778594723506854 2470866798957396829 12748632289398142001 12286466702311978181 4918582968673095823 15211959232497786340 13663699162832804811 3338547693746531596 9025551529999610080 599545961917200894 3084095897891548226 2992191391849806051 5146929013411356773 9077792230983985069 402737134226512980 11290447332172846635 12140394908309732005 12078821928037266480 15416021571148199216 7202807618853021952 14862057872385893069 11308131968352716715 10029938331358780958 11332245629486132714 17546953488637745780 6905901843989457334 2002606575563461881 1419940080598342672 4478004587545582856 3171593875232998983 12524433173548679713 2319722080618563298 2452246105287305777 16363663446697103338 10152932693528395090 939613829891054437 3063862190105029082 12099530653064715232 18410788286080866911 4414730778055409511 6786681037853534799 11417341060265093185 11030022987472147721 1173060422171820729 15610452160906367855 16055302727969299587 2869252382296876446 14005534463223129964 10039307146994376941 10611850378217133032 16520712856131906067 9140589541485236881 15400570318456301402 2524133857923348307 7475018044396570787 5615082885518992135 6935608045765328317 17064922064335888964 11386069831897148481 12028749972539304156 3261085836472657316 11343396099076457680 15393399997018559873 10824905306895670991 14472396266082943307 2832674461884362523 6466198257151324913 4984312454343419287 12145218226948486699 4037566345677845390 4183775919090452763 15197950340374372493 4626053640094797828 17722765476100053227 7551472828728544983 7925598060076024003 1736985064840413487 15221470739735325780 3029723019099357115 2744663570463549771 3734855579043341485 788656389631816989 17049855459088480091 15572002516443267265 16676689071136991453 17957566207755523070 12134096158514558864 8733676088245378007 9666894524117014412 7204260467560278100 9121252841304185931 4804068290630878476 3955104540995540900 1764245845898091824 10265616313414499915 12512022428690289410 12593363473972461398 11382339091178517041 3969381598209794057 8355916170315287867 14158301246314721155 12293242576623685177 15411154191343637698 9069899801628004806 172847198643704737 10030053730928382983 12747761080723966799 6085323253252870120 7057611249796158942 46069925826345200 12056838530736136195 649246635962470871 192099475010735432 4622108322365335681 12042085175429308611 5093064769196254249 9250767287062397447 16089992721519866649 18179063247781618179 4438231724860413858 3189210920578150490 11711874275400975826 16521448448932077436 14492262497517879105 1941051123489276194 2035776406558931662 6351463578338831188 13800021815528640450 6953828666047695301 1459311890334748408 2713374592917377149 13939095503263332853 12223231215457907904 8684937513952978639 10502897056698885904 15054824430294413168 13259204788859285614 2982343707943514753 464977338183464449 1610284439537352138 1790307524275484643 5417392151425499112 4526879522300185087 13598712910092859231 15601413105096441217 6751403694125302699 8911318437241255958 5600520611262113172 16936834127496380059 14764603781220147870 12842209044576931169 2375828361724698562 11333253814578633166 5213045905078121562 15773012157038228243 8280177764429178203 4782611845128602454 4552880289812686790 10780767464794903130 5708005342892896062 3747550888787016700 14539745902944457664 18422614387335802570 14845785031401218697 9809037595757045204 4853900306029275720 919618922638191190 6753901988036374829 15310992084789978715 13209033391232252950 497194433635929234 4552535420278227091 9741115331483018274 11652458571934853568 18101137873098603427 18328983253752187484 14040621404045107324 11763729883625553016 12113677562982599749 10370809343279580879 4414605715283842998 1432644537559818621 17032850744542135263 7841636945622009699 17073075247227072036 2662208845814707271 9572924890131865714 17881937095273379474 12590094512955228556 17170114045298757802 13791357272155917063 8616267770892880115 3826775414497150195 3403713515961043259 11034200673361577292 5721169068748597268 7117463230413915209 11868467266033718066 16032764850883533008 976309730607522721 8240142810832355515 18339842785341490293 11776849839366920020 5496266371712069535 4
next_genome_id: 10100
next_species_id: 144
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 8, 23], [11, 6, 25], [12, 7, 27]]
  splits: [[0, 8, 10], [2, 6, 9], [2, 7, 12], [3, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3313182506986476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06320165407127298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.134081404659478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8454508475557926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6988057180943452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22165026382995057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9091093130118681, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4590361120821762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.483159828279527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8863535522580261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4466743413579034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7554702634070575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17455258337029167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45339512575732716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4301132435518788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9881395499130071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06589093411521224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.940210475607151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.253818253412725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.025279593610372936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39037506016621837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19865395074832803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20416442274098268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9401377384600516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5972877010934545, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.622666323186144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04136904567392799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3779973098057855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20349058090168437, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8413251977761915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0292602130278738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0626144339312913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.527680383206627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8281981008154342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40247853925085536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39559621711582, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3313182506986476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634595289421201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0972331631882533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.134081404659478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04843302380125236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5604814226544872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1925324973851117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9420415338899482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16455882549369716, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.256993802954646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3313182506986476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1414741519562155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5634595289421201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.134081404659478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2976212485376915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8454508475557926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1925324973851117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2691260291824234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1077501258917104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8357661822553472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27135185290426517, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0652617256826917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.145644251957608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.895143148113609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0275679374029405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.037651834282446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4191292393000423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.026896938535213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46602223675179855, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1689970613346482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08489997042370986, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5566048981027327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.025682122039525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0772006802942657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5805421757221609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29612849214849035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5716479216935415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06944856621840834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8716234664987796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7005705388700432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.811219101374156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7238859230666719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.624008313857537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2216402186275952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2542833699706053, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3196800540660139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4452692708717345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9294440752667363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6215706872744455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2788663223033523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3196800540660139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9334098125868519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.697863357875131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0652617256826917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.145644251957608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8484850587674152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.895143148113609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2137163492656815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.013758330101010813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19238747420780808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05605752531187069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18937664072522353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.624008313857537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2318181120130991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9334098125868519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023040314522928318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7789723607527206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8442560460244417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.831545298649843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9334098125868519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5442657202840876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.9720486475631716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.714503500103876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7806871360846845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48554299906894505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3864329944462911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.624008313857537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44018376766570694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6503195070708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26272070397579617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6922155176150673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31760549210691585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3196800540660139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9993847383995296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7916192299401039, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05818334125455771, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28020436740634025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0652617256826917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9818635442727385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1909962167038504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4806082935406493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393685193174824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2687224249963447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2469691285889066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6115401434010318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8460366157513544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7137619231661422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04946070966678946, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9836036319395225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6944767243653732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9707680806772336, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.624008313857537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0830739241847427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7783112702730125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8976402475772534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3920254581186958, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.544012625972888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3196800540660139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9912423303911837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41987753798960303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24949483156294344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6931778765980185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34336336201447315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3451673682934008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.582269395640654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3566661775478424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3411169365740083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9200866777371264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9956547749815046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5929174037140963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0200195187740366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.605338134203825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36586409871661263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6051778073888334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9966622085943648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14356882030445473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31903856158212385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5393161435190743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9510791473448561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35690726620169244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6912425932320923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.605338134203825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4134500613704233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45098514582994964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1159124216862732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8002009919123652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35690726620169244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.143315581079346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.851694574728751, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8157054622604124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07742604874923109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1169641442122975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.729677688444189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3888729634742104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6438957554425202, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.536763602921229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.605338134203825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36586409871661263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7276404854331207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1355725731654256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4409534245189102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2699480850030578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15668647007590014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.108851904334438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5183389325316983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.605338134203825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36586409871661263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.538832832106138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4080282151974328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4077971600486988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08044103223279575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4994284970608809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.444649498488819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9867356448079007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9573130668765537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5858002708384837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2928917992478002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9355515818593645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5254603198075345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8002009919123652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3638268612532651, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09992759845742305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5552119478429274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8478858278556943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24464801435366368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5654764474030678, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8266033179161223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1829619573099217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5123189694465795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7730569352167842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5352320269087054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0383030253694983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08860858134420979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5379747391678271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8002009919123652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6754019368613864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35690726620169244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2073003994480005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1999942671640396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30421221863508097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2171483322602517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14279117605739905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.411144098613903, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5481737738520862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2049084817065072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1059567573160185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690052693369958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.056107183335579514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0337326422323905, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5938237743144164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.260901768628078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2686155851850388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7171003652474078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.070544150716202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5514155369103537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7262076003865134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8193721086380727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5275841180756484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8023743755367903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1360286761121303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8996217564620723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.06144731846267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24933054157162934, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9058197064643605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.854592955811516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6637151087476285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1985845078726654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5577460649453456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8353386019008715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42831678406195844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05604581483515764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5023951546488654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.060183178215438005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4537693564856233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8010070223803323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06605133736510349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3867532372238333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17907752375133576, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0991093280184945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9110404706181843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11290916486441915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6701127558731601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2512854481468416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7833442006864708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25252916808903386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39442852715382193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.64039861612148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24706113539036484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7692567534414052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7008669927024813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4434598959840803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.010704581909119104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3240979675114674, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0732318407971473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3715742032975793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3670306306204922, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0808120460453553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.464419165949959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.923434530730646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1366650636577187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3965683535761153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9189553381822507, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8256582975069708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8650160807262711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6758274021152471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.821599392535574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5397924942163927, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.204222991787461, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9826640202047563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0452924556431179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084517623528399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8689857334982372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5982401244032372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0838869119821972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3305099598665464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6623755967980625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9450568494768858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2321519369294463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.451870938577845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1235884225064125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1166244427357502, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6045100559242578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11503292522309294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.161908573387526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2178140901620251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8419470575274531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4267319049547956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.43516593029755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8109611311012133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2887908128719365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37663937069136977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7477098193417047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3703507256309928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21011557196265174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0981321102613093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6144538604713219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8608629890123339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14523035711570798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.74839751144002, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0026466740789503618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0160232439785366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0698658969750101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.613064393711905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8321198377727352, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4620041921680982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.103722301488239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0762101678445504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2378128151834666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9889458730633802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7228779166502497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3671084889816031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5101371497501792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8425779240199658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4921982498274381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.895756646864818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43802453025234767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3671084889816031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5101371497501792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.083911717907904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2497528523305799, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47779827138577957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09208152440316009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3045960957216651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2824717881763106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8093047245466802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2378128151834666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7126596808762764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4932713891124123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8419470575274531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6078790458889537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8320573054466522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.584358960427728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.670312540941392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4537293080428221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09943397447943052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8308909790516404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1859676864306734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8731589725084028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5153133876184599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5508668624664589, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0016070708178980708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5101371497501792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28845969163723495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8673111887586464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2994532812940178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25253237394034506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18726098044767053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.32521859800586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9211896613644528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7724708762887018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5922235696631818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4997496508816603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43802453025234767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.553034534642755, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15638863768841066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6033702942506726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5101371497501792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34009415710515534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.576501537860251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3599192698871199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4235913650080976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1194612518315352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07485281068498073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12157564494882445, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0512445527856609, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894802194185326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8093047245466802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2378128151834666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7228779166502497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8419470575274531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4267319049547956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8320573054466522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8356615773190429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.855414056405564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8425779240199658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41378588610075584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0028557614549753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4274624199889918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3879531960104892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.220690415261185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9799424858973873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0194438948825979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.884496245026882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5611601344636292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5405299187895825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.982995148488324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2991461027167408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.92576236355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7101814779501383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5813673415084226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9741765511394219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9146916189012586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4419866226275093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7156766153553407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6355070540906307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5685042748185059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1395941945311092, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6874462701069635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.055717126036366915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5854429236575704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5310985905977729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37854240198078937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5279846338577663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6033680539423927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6854262651155947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4313474886742622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02884335302976282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1834652804613572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4018236126376094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9789138624455272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9440146336843284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0258663460781057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8296929432561853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7258038301929091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9054003125542955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2630285877957923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8571107196781311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.584640440493654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6749991873368942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8603352923601814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33858089245974393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8223057486282572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05177975691775938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.794849771129985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3521335993848025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2842595290724583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3915240138433855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5398575206880506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6264328675352469, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0777909671575574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21312030279303062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5459643811322374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.501187642902446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5477993941712698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6282898926495428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4226279559122044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.023109847975406828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07302334248712328, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.207436905282801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2274095056217942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9240142379965435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1138520976396582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4725595329705934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4545714233065361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2833326898616427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0886766023548513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.04309612492798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9987531102322973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.266046767737489, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5480350260873097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160133502757713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25521617860222334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36243180603213115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.71406025638511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3801400641632886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2472865989637505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03235528465660553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3921653139359953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9660046055264293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43464496284966914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6542849621196358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4365183979976367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49442244429598303, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18977881430477922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7273251365950567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9194984248731853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6833416566063517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3274028711634649, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5607334793369525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4204907750707807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.857463822746269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.791486962930464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22280256166759493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1661447685470422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.821262403683797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30242483495900074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5685042748185059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5787038104896687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.011206269926452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0301413935230124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.055717126036366915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5854429236575704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31855145384465905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2875393332529038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6071409121623277, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4204907750707807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1591570731070808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.283099649063825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7381099159532537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5025944388994783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1661447685470422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6355070540906307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1488406164224283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656430154954106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9235587569493886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.200038576909969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4289613182742635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5854429236575704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37854240198078937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6939361900025083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5425221697703787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8532736593195389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3955612572763083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0219057719414884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1970805428448947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3471709996769596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33029884986368085, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9508725429640483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02094539525420558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0628204550799003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9335233304845971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13642163489266168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5224734737923322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13247823841729345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5999712252621968, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.573956904477918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8452272942992334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8167726972507121, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.135951610404617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15815824645480636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7444446677652203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8661120888980907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571738257914363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9464263264141609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2744380729211259, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4195007262986, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5596451917455829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6114697538641363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.575665667252375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14239281369046364, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31418218427057326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40701362038742217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6386969049464843, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1448987444624874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39687338011439355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7687400227959365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21819769796513855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7666822341722273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25169391697077326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.855628234947754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5441575763814683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1215402647256871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5901758346805868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.134873930838747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.050744327971014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7449525796254489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6208641921730258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.517085108218407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8286371382675995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0731213767038588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16293414845275933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3823177274017341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17829483014344993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9210273563401485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6277785374682603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1343396693983456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3887091592330787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7401318000034012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2407695107472078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0109424862644103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04039647944313107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6464104933417236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3406253416503453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.13799471877809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4840887121286663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.319995399869412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22107683821375884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0543289628646195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1338840830850243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5893509622366385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8700421051926039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14514826356970034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1401235712437352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1731643944845881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.003935134658132083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7129624687990197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1987150161507283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5961265667059572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.658909465478816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5697304388905864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5742133464983454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8941148885193426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4979761325805856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.351221421950569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.557259688965112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4354619514297133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6962345219969863, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.918038642665891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09151572883979586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.413050751779886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.800724536884616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19497631010022132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6082045220472834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2091210551123486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9960597707034817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.93943238664258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5620124838465538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3552185371302983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9538158603779319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.279419300090891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7820425186660155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4736127137809838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5365735112361855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9116246291850585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.718019915922236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1666715626423498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0807312978134795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6395216102992607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.939115471758174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.059559956036413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14853934675835878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7239367339396168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2087972358984684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.969140162973507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4489265192565746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11642050973990004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8851149043803535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.537564134241985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.013935165250194448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48575629494786454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5010131366544924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5776474209110668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9271384513948324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6232124184189608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5331687040161861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8130813624810049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39867369497244554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3627966334290216, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1947603396076911, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1228336767211125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1765672097951858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3780199378698458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7127699286333768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7235117416764465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8385797113123535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5708404279185395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7277451343403476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9771160092954418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08674963918356848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.680319933929925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0781101638482475, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1118900498422275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1334682095296413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1228336767211125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.237685391966442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44385483360732003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4128451435311546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.58893840728911, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5923578610012292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.055187310179667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2104088947278964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.244771317211931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13047925118406822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4805037543033073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5917782599756296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2617779563065792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23686491066426252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.35150573201494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.45529525937143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.648435998240992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6164348235112695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5714836637985027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9282781856619047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8389543516473261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.633786523069041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5735162987888172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9255738360310791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1339804582321122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2642447114254756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.448275830569516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.12950736539291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9068267127595653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0368815530639086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.237685391966442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1106733982958579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4315513128512891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.460156559701157, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9719217545995442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6470607346145105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7506175925544953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2704840854836776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0917117108140566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7140516884268129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358135150981395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7420031955557728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49924949396921847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6836047444928754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.932320567256403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8663424771785955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5303089301662316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.308153355266599, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6146818621484801, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6285767145269606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1228336767211125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5420197434077848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.165974114083967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8367116752560845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5903318921173948, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3755220277320739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3283283647355812, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4474229561783454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09979250856001404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.237685391966442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0939101603557653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6966393836370518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.58893840728911, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.076995406582996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3023580098276075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0407806054429223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.648435998240992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251923372128173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7598774235368653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5477959807739962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0006478302046202256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8186044414109936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5166238495306779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36682509836037747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2566947458953817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8663424771785955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5303089301662316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.098957973944355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14483471974106288, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0114811709672469, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8775074976869301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3380116881570505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8198393113442257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2435841675776604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.966844611008506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3242219671204514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.680319933929925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.435197829428537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4420205205608996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2704840854836776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7468782610258137, enabled: true}
species:
  - id: 49
    best_fitness: 10
    last_improved: 51
    created: 34
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8516344633455026, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6973881061192853, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7527189193051866, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7472799684453693, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8541340462264826, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5221183154405282, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5967233031259691, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1074982276767944, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.28867249884666496, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5885018347554002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3510833341674466, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 94
    created: 54
    members: [10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10017, 10018, 10019]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.27790787877383233, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.246022584902128, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5322000525166528, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8699682466876966, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9790129892825166, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0610448559914814, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.029712989851906, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2149910723121213, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3243199598222531, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.0802490348457145, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6209781629029296, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7832352548550655, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2731273996271597, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.144053902874001, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.21775469201677877, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9013054570655091, enabled: true}
  - id: 88
    best_fitness: 9.998453821812262
    last_improved: 85
    created: 57
    members: [10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3837455037118092, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9141739026095466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6286546493376868, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7231484188573237, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3246853697518757, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.6211709415547593, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9866341830112126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.0839994936818593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1313083667973096, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3265023499883886, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9482123336215451, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.12449113570193032, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.725849415304799, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9675472553537383, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7637970606138302, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0656569096156125, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3781326966432683, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6086769286836438, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2916400521762208, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 87
    created: 62
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.40731553640413365, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8819594286025305, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7887616469105722, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3372989161192876, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3350084119488018, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.19851919392028955, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.94815022813484, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9080551182105774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8362708461132264, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.425942304656001, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.21567123831007995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.920894213219625, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7995629255772039, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.017080568406474, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9745864887881714, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.04012537486634288, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.05542726354388905, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2487866774316313, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3094794073905271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1168101219085386, enabled: true}
  - id: 102
    best_fitness: 8.375803246125079
    last_improved: 94
    created: 68
    members: [10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.11553627315191917, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.875020100132327, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7894802194185326, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8286294443999063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8093047245466802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2378128151834666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9183627538940812, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7228779166502497, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1864261492105694, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8419470575274531, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4267319049547956, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7851539139695651, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8320573054466522, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7867227853305222, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.584358960427728, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37176475853774227, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8425779240199658, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.37663937069136977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.579631355171184, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6078880593199436, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 85
    created: 69
    members: [10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5968096671588157, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.694576960067466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9115257571473938, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1703106874069484, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.732453253529977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7595137641775171, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7444443120145046, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8171650530838627, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9815169060621673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7349465066052989, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8413830999369847, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9369328523531855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4993254428761387, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3800059832371616, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8186373599872505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5708969772387409, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.317210027500298, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6728914543505604, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6615252180661713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5542423630237424, enabled: true}
  - id: 130
    best_fitness: 8.375803246125079
    last_improved: 99
    created: 90
    members: [10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2175138724443721, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3544844382200087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.16405647057482403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6388009527663443, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.38872588355066484, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4228214620385327, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1526303881731608, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.0048462668301985, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7321724995098502, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0768247949859995, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.44301857462414473, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.683017795566223, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5308452862654889, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.365953386385858, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.9726849011631953, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.5367622619564694, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9807092089639626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8601529183542751, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4211163918064837, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2287843327993895, enabled: true}
  - id: 140
    best_fitness: 0.006274369401605033
    last_improved: 99
    created: 98
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.885073910326504, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5088818932777126, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9935203821885146, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2022033288394485, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2616084249584945, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3305255695967693, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.820708326643173, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4046744693335468, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.210407125453184, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0410587023838576, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0528419373552955, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3747464686103112, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5947085167922218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6152674148187192, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.403906077360517, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3964249905438595, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.833403932418348, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9458928904993547, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9509194203835245, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2329782743847133, enabled: true}
  - id: 143
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10016]
    representative:
      id: 10016
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.12809101898819075, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.41709646360244396, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.714503500103876, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7806871360846845, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.48554299906894505, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5454730437784255, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3858547713071041, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2942688923441716, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.6244483814521042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.04255025995691253, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.015109347097553155, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2680358824312914, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3390506382598253, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7753696049072405, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.336748177718171, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.49837521712485733, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8752873213659791, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2024967591600999, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6480434942177057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8481503168993041, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 507
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
history:
  - [0, 4.380293030791585, 0.06048138854321512, 0.4646087837499544, 0, 67, 5, 6, 20, 0]
  - [1, 8.990235977531974, 0.18572125769855818, 1.036932907856996, 0, 181, 8, 6, 20, 0]
  - [2, 8.990235977531974, 0.15646254810993684, 0.9985105113523293, 0, 200, 6, 6, 20, 0]
  - [3, 8.990235977531974, 0.3574284992746945, 1.2393665759752386, 0, 300, 2, 6, 20, 0]
  - [4, 8.990235977531974, 0.3171551516913881, 1.2296743438371245, 0, 400, 3, 6, 20, 0]
  - [5, 10, 2.1884688397926566, 3.2791673809273627, 0, 507, 3, 6, 20, 0]
  - [6, 10, 2.0701490003859027, 3.159473243111758, 0, 600, 2, 6, 20, 0]
  - [7, 10, 1.942565748716231, 2.9412044006188522, 0, 700, 1, 6, 20, 0]
  - [8, 10, 1.1897259338090433, 2.031092796406121, 0, 800, 1, 6, 20, 0]
  - [9, 10, 1.074414782150366, 1.9465408129776214, 0, 900, 1, 6, 20, 0]
  - [10, 10, 1.6507670591443702, 2.6624604422196154, 0, 1000, 2, 6, 20, 0]
  - [11, 10, 1.1666079454291869, 1.995743899600677, 0, 1100, 3, 6, 20, 0]
  - [12, 10, 1.2962003560499624, 2.073260724253698, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 0.7620723613803765, 1.6433681637538338, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 1.2743386226734508, 2.0400891763501905, 0, 1400, 1, 6, 20.01, 0.01]
  - [15, 10, 1.3961115230575192, 2.0809864644680016, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 1.272498063611532, 2.2670334767918865, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 1.5543361738218118, 2.421224651046605, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 1.318386792949855, 2.150486859487619, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 1.5320252231019165, 2.3164055124233776, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.9454029851632881, 2.7180121340307544, 0, 2049, 6, 6, 20, 0]
  - [21, 10, 1.6127506038609973, 2.570034334846094, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.1313650674314464, 2.8888134215188677, 0, 2200, 10, 6, 20, 0]
  - [23, 10, 1.8907597878248816, 3.077411331520197, 0, 2300, 6, 6, 20.01, 0.01]
  - [24, 10, 2.1421624674665374, 2.844696203625163, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.7128619593258734, 2.785150354922934, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.4474055282021467, 2.678277567964446, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 1.6103655515088746, 2.578490332409447, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.4160984074215244, 3.1164917182746072, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.668063990728114, 2.806520545448242, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.3254448470173068, 2.2826072243964575, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.1490265288157642, 2.2396387056642664, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.6577906697633538, 2.5404118973702046, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.6543085641360287, 2.7798337263074933, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.9211358596259138, 2.678963075189634, 0, 3400, 9, 6, 20, 0]
  - [35, 10, 1.4587760054222958, 2.133806683119667, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 1.6572850223494404, 2.5244677984989377, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6924759107081047, 2.358861604349646, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.74446324352005, 2.3469273527010306, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.248973411155607, 2.149291809102426, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.612508301591399, 2.30151914622234, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 1.6038873249407062, 2.651768244474865, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.7806592677924815, 2.6575018894445765, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.9597518188305616, 2.6828589863693666, 0, 4341, 6, 6, 20, 0]
  - [44, 10, 1.6801733782726358, 2.350132862586087, 0, 4437, 8, 6, 20, 0]
  - [45, 10, 1.6854096313066538, 2.605050816041284, 0, 4534, 9, 6, 20, 0]
  - [46, 10, 1.327140355371405, 2.3030723772365596, 0, 4627, 9, 6, 20, 0]
  - [47, 10, 1.741251654037591, 2.4916222645258546, 0, 4727, 9, 6, 20, 0]
  - [48, 10, 1.853791606767729, 2.9690054867205715, 0, 4834, 6, 6, 20, 0]
  - [49, 10, 1.6602054141231912, 2.8108571559582, 0, 4974, 9, 6, 20.01, 0.01]
  - [50, 10, 1.6321653930158748, 2.547727223254533, 0, 5074, 7, 6, 20, 0]
  - [51, 10, 1.4469990667867334, 2.4726606600023224, 0, 5155, 8, 6, 20, 0]
  - [52, 10, 1.6812672299312457, 2.8704505898955888, 0, 5209, 11, 6, 20, 0]
  - [53, 10, 2.2649982911701785, 2.922014717308652, 0, 5307, 6, 6, 20, 0]
  - [54, 10, 1.5928013976410298, 2.6721409593790195, 0, 5417, 6, 6, 20, 0]
  - [55, 10, 1.4131824081766564, 2.510458226443704, 0, 5516, 8, 6, 20, 0]
  - [56, 10, 1.5910557144828354, 2.753117249226602, 0, 5610, 12, 6, 20, 0]
  - [57, 10, 2.034235126515537, 2.9618023761287344, 0, 5707, 10, 6, 20, 0]
  - [58, 10, 1.725035590845352, 2.7392505154350375, 0, 5814, 9, 6, 20, 0]
  - [59, 10, 1.8469364250862503, 2.7948489640841827, 0, 5917, 8, 6, 20, 0]
  - [60, 10, 2.1457753852490997, 2.8420097622952754, 0, 6011, 8, 6, 20, 0]
  - [61, 10, 1.9612667397872194, 2.723849941266711, 0, 6112, 8, 6, 20, 0]
  - [62, 10, 2.018269438983208, 2.825477807673021, 0, 6213, 10, 6, 20, 0]
  - [63, 10, 1.9477227960344232, 2.591493077364738, 0, 6306, 8, 6, 20, 0]
  - [64, 10, 2.310887425813693, 3.1041709510180437, 0, 6416, 10, 6, 20, 0]
  - [65, 10, 2.304736189514264, 2.8020207901794087, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 2.3841846213731968, 3.1075594797368145, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.3069925440490042, 3.030799594212085, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.3626578518254315, 2.890077587235442, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.1116864805356, 2.906724582755892, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 2.187068648488989, 2.937571412854044, 0, 7000, 11, 6, 20, 0]
  - [71, 10, 2.6964477246653415, 2.9390789322275386, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.33228676424131, 2.940517232116296, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.375774677846121, 3.1574004197647723, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.1072466205308724, 2.979682205588524, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 1.7680106771517423, 2.7618186129694293, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 1.8816410104775778, 2.5837896919338705, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 1.6546031242585295, 2.5064929114908385, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 1.764436115866979, 2.705960000473708, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 1.852565264362778, 2.7278174022294173, 0, 7900, 11, 6, 20.01, 0.01]
  - [80, 10, 1.4501604496424603, 2.5993848903950205, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 2.1481403893481685, 2.735358176313751, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.0190407244439212, 2.7216658646893794, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.8373362413597303, 2.705403377326453, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.8506755269086481, 2.758805829665829, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.114124548469418, 3.0493763907860445, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 1.6965828739679145, 2.8480195207264924, 0, 8600, 11, 6, 20, 0]
  - [87, 10, 2.4707600652778106, 2.9218801878623606, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 2.4301810916493802, 3.0355381579832583, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.07839979583723, 3.0131992180069673, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.9915863224133015, 2.87374377996253, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 1.9902801960918624, 2.924440957290899, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 2.050413041628123, 2.9855465824789342, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 1.829829430508045, 2.7566656282572404, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.1845208214228142, 3.002552288405714, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.1982360915342714, 2.9478616496974075, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.018037188270082, 2.9040605130106427, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 2.415252771668906, 3.058164601774804, 0, 9700, 9, 6, 20, 0]
  - [98, 10, 2.083032134194665, 3.1155249486824608, 0, 9800, 14, 6, 20, 0]
  - [99, 10, 2.0488638960907095, 2.8271811232884656, 0, 9900, 12, 6, 20, 0]
# checksum fnv1a64 68d9486c7f695b8d
