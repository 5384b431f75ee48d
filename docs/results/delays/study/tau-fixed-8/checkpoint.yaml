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

rng: 1225549686759464766 13822810339506005605 14868264874544361070 17187925476775445275 2131653379601042088 17248021876158725697 3432296658606932383 24607125204355629 7450765520617418825 1185827326964275216 16616352834211016671 2444622779163362404 13131903815885764643 6283718340691994652 787330245688269103 9054816660911943664 17058979178783523290 11376044461084043268 2478197306622504807 15161804938729913348 948346467812124978 8707956795005560465 13612881036551708519 3561707185530735502 13642272474185350968 15560302793406775920 9470179977004455289 10452950687675635347 15733313529809297743 13776357155121110975 15753361737130975239 11743381817921831672 12718989250441172216 10819854388296720462 2857894045286079234 11314660361278223433 16221367305432278279 1906713797623092785 10287635508170078908 8649997114243639224 2105999494146058953 2224447672357073572 68005736736739678 16834697720221346225 2098761401006556908 10054388843234474925 3548130450222900300 10930428907274795089 796750804761341329 10696927425043582064 11772305299495899521 8334391066597657629 12293440318156652307 17657073289631652005 7213120840827830882 14252002768301359076 6747458946340107327 7836934465338990523 8000670975643863922 15799136568038596985 12619113923269986078 17550196551486423647 13737090315033670223 3078232954650408203 12707389889915108238 6492396597351344944 11345613080419316039 16076412037452814870 11940482957736362860 11365452114106230261 16841756044587576511 15318892889828636286 2856934373301442751 4764795460197024863 4347385168745963031 1085787658328892328 2183612608359647297 16386427329376416393 13267033240543733489 16579254594836502155 9036411495443105195 6854416569109008605 1407038055896568917 9984483915998668595 5577555704821267735 11258442663352522096 7567305108858214794 15549912429524049064 6501805483848561945 15078665445188190683 15393930418368098153 3891561053081148492 10595536980482494037 16740868250841033433 12960272635272202343 962503320229886339 17644454501044975978 11519862342681419076 15040053388772024795 4553851976068841036 7616164520244310419 10153376503796918564 670159311817960851 17156602485785361149 9116713860417641226 8847614776862427052 6653930500075502321 14158877784333298685 7254356192562094637 223875500822672295 3857268860805821658 14098263147822579412 6638138574125977616 14136889247326823130 18007972561871504170 15882612072325034416 1744943873286421706 5303794604665757475 17641255860407047139 4882209547957542567 410403764893395421 16236108812791386347 11276539361918700946 9408349234411884076 14928676584239916947 4827100494736223377 8746466636327417283 7013577307156154505 17274506284692159547 5422942402504717076 9224483515388033887 9685957091936310369 3777165427224434674 7608384886911594823 9597523909204389097 14799971049353454225 15908727216654935962 12273780831697542582 10758405035485412407 9251791822507921448 6310294984704324277 4624893977877464189 2117203416770610653 1876678549967467569 15978283607014056299 5053074523187843462 5352434004728738466 6641983114700319862 10333282026336859561 3374275520054161101 7210457415233560218 3933134859678239189 16529304267688754586 4677681568337529344 7386253448561958699 13687884681750023130 445767574417641095 10983133156464301114 15505233761092563547 1742708186310260236 1511881069934974482 6660219848826578958 12807367542764542140 1662177710765281140 13567929626594779516 15349391143226667141 12053124850198989887 4589690810141665697 15977177881063229391 2859593599585098145 17188363602037946145 14245814518416650386 4001414523111558040 11034601956279730347 6817119089631996709 10772332573229097895 14850653309057973712 15206650082333577103 8220147172696269366 4539199136932601660 11846413070420099588 8250643023649873805 3679147275350098124 10618070705952679095 15274376009473420893 16860470155988818055 14220995088373923560 7136424135330764284 6189520293286920516 9888843716850419771 10226390274029509388 16002349148464226393 10986562963938453915 8569186782840096601 2044573208779003320 16154042806758843672 4711189028823386590 8120988494272599313 5210487069664501593 14420359486038582914 7538232179547492775 2925037553609675454 17735290060793877915 5124173583014744657 4860039913461680907 11875910314645156478 17686247630622719226 4805194897839039152 15557422350552327445 16602866674258556903 12079885998847554742 5222258439116834848 14916404518380610898 17118995560115407472 18115832870280830353 17511689473876656023 2351575495963052805 6037078563409435611 8644815919625323069 17299782724285681078 2554422446685022645 9700353399288306184 4958814182523419735 14402386334808950781 10772501194343218542 341774442259280742 15224119260314609791 12864338138991207908 8322945581238116418 5667038096992090004 16179979882230709795 6059002121606445517 6215973152305871130 662039197946555176 1993191811976592025 8354767964225524852 4899796216329091468 17401199717158865738 16652313659724794607 16007813509239041954 4533446449294029967 8953368281792462290 8060114385435913616 17153043359641913065 12196676631163910421 8693693522126943174 8575797298189544370 13225328756256297149 15001783474756409550 9610305922930048429 2571817739714833550 7550205263279168746 853146685258629070 12822179916621783996 10675109300426106414 384671937388738751 7857668024268020740 8692109638324199278 17515583911276986667 18060835089451429730 10951646342277654690 3301475025940970392 4145512314716009830 6177906765242061427 7427619378750127409 9471000946312191669 13177306830527683489 412886563242839167 3552127376579681414 574541550384581519 6988286866207673579 5468537116580513741 11635753493842799177 8646798049592126328 11667501405105062878 7223756022188782215 10318194273991762507 10605173317727214705 5325825841554824519 6058308337095614646 150823812806701961 13711347798467654077 3903470851485025896 12208574292584404654 12039710482330052725 16328480258530427823 3498393318388448780 12410819158003109781 3746618053813081099 15335307082538687497 17608710884609691276 3160440345969782059 11170251362483290922 6623947254182963068 8639542706986437569 9277772167135336842 9902636585716615923 10615358533243911774 6954124451163860475 5547347056175939214 6360774578061339937 12845701131010720034 14949729752608423774 12561755336205564573 14820436430986837596 12880534123696511618 14165612751122237043 8525120843032437784 4321346647538366446 13536594787330423420 9322356748640302400 16588090456685495365 156
next_genome_id: 10100
next_species_id: 148
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 5, 23], [11, 6, 25], [12, 8, 27], [13, 7, 29]]
  splits: [[0, 5, 10], [0, 7, 13], [1, 5, 9], [2, 8, 12], [3, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7169056857187721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6127786733296159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5713079572857955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4117755016220038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13925956604540612, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4325915741886268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4097594025721425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7728877140888748, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317263490361545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180066069364135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38948525786466703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15905701960702628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4689806303436956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.412157925255844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1408908033671952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.551545879908774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7913770097742239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0310084761591143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6053652948395213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004794157852248793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45309507370462887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5436507297517188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37291884226580474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6236802041766775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7367181761685287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6213028801887925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12843382714157126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3730473903100414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22615049331059267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.378882526748402, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9128864663335979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.328343859844212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4433922646313895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7006886455551612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7195829035433527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48814717042870337, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.410761734303786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4419188535993359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6732038071377975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.74513309296301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09367057990205208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7630716718108874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317263490361545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38716556450898343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17959106908891537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5734640352283111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16343905987625193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4547788463030361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17301745255969192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3461040659620818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0696738798461762, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9402102523441391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1728472846608933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.165437327086618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5543455239266357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9357757984792368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7181187646799064, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3374784336493377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5260301515950907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14078257847062067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46042782275654603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0034506238134559553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9495700953979438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2566054445903458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7962940954918808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6199801917020339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8384372869891936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1581408932166517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7659197773697246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1463526204184367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708984639470764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7323120773713239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7346621932726696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6149055187568895, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.723493581553915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5259456203953019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7751954470627078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.61274157019015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3087513180657022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32874102132871097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4472745297878467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2367252020174988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708984639470764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1080175314051035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.158883081199487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5546899918920548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2593081110145019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3256225584441721, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8825233646363628, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1386816458310964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7585194436837797, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317263490361545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.623442217391554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0359960727198314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18836857224289835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3066493685140983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7392232659462588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7120301986269191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8405550891501072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22321799527477237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19903322502269738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3576953615248513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8625836742411058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4594188194039029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27888420746827947, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9412270762528476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15114827825871668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.533007393450371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1255305152808974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2215506708049215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2508133615808499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0828776515292804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5288061860537216, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5525055380850369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.030176353680897217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6053652948395213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.059815020487704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6732285596282799, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15211239389272624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7426231275492341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.26845401746862, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6089319660974123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8807990427513341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.48438844055854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4112335737009365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43042122982189046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2857259224285484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317263490361545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5658165653433165, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6053652948395213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7844816838309958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8188189880385905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.183979688656751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04053624833194985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4103026351269223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14823475751134305, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708984639470764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2579522042294509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9743998407852779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1634590772015034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3160181463853808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48270110154769463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13794084297917422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4553499976664823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911600689187228, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6053652948395213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6492372839256373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.323293697807006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.961969609807866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12851272182408846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3575822861401377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6708984639470764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6061066616898159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5963947252667716, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5090516181119087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2805218283390284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36504139537233693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9412380229758215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5453934142053596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7538825541154713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6007561491799944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.203878945095874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09164640367710375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1030217347957645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5870369987141806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5062261782912342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4308041955325772, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900807193944458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2467117031775161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7316417333109992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0608372408490596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0663693448455547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9761636925597672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8700403801659203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5126649526285402, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25711413632857777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2895398639026916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.794522893569345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8995851641964965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7355047318384276, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3652625528414122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0929211378565948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4263919274864927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7349702618141635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6230826912878242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03571068223091367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0079676224996903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7322521717275645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4957941987995753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29926579624692273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.413372308885717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4268187522445461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3652625528414122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5930272924467495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5646744681526525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2481183711512918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0595353689966545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5871625940326988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3199712284072452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.739116009307212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9765745161384658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7904923320565123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5974580607073691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3652625528414122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8736977134666435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5412411462383817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.033333989531927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0616975787859142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5871625940326988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.739116009307212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17264091513181162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3689126996143317, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3117779915904082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4422603677181896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.940523977636759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27218336185736347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6363690056561067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.396101369812034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2635230027116522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.739116009307212, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3147165516462027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5871625940326988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.521253389206118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9592936734043587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2435747272389586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5040151443740384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3546138568655572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7010220533795127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.362933997591712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7076285800953646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6544430253351723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37828345319359596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7855529538584953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46992642836078446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.162098402092897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41171513104573365, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.521092067720366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9789799574406659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.072798257424702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7527681995469951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.080618342236641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.43588595199954194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1599018617056545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.959810612042378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.034010025515901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1721983305269392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6363690056561067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.543286798437776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48016266920412165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3466337340437289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8570324596136447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3556781524402903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8554527995217491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.751204614822457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5307768875875434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0389790841202262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1069498605442734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6218323436402786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7700239583889988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8651130442834298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3626467319769995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3765004393086784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.846656565090092, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6491986241249104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4759149169163912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46992642836078446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25145884430237775, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3652625528414122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222085618718414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.96053892766102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8651130442834298, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8332253784414914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4245871611349895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.063725450537199, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24443196291357805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.249753449544789, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6665357998212944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8043772496930546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46992642836078446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6633875074482548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9565504684557461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.760721516198916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.05379954295035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6363690056561067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23022951516609047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7539870641024753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18278510640056878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.36674294772275, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39081354751276376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.480687139248914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5493956607807298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7997935285498163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056013472684977916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11333542774029648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1759655752588585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.751204614822457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01552059881898904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2949107720846043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6107129630242154, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9089501732404037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42527721626744597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3632504732571227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5644207184996163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3373216464086837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0999260054625735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11372126137718663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13533604248277897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9318326272017963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8147069241939748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.294192564226147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09249226852190057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6137085886778622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.186161366106362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42022134036610725, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1079345967750225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.280453704620854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5214667747639694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22527180788394352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5553055385860908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.241094595433286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.800101815370815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1995137620556606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1559980048381242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.464445913995963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3747293991420795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.488175414093461, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42022134036610725, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1079345967750225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2486775391703375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4790648748090485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5127089809633815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0999260054625735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6314463726493988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9318326272017963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1881836407973743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4102293457572104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08759493079182545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12299504025177099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9854027503419569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1286122651766832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6779514346637036, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6809303798422706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5210460680397007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1035109350593033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9452728752295803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8030583393101444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.376721055717606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5536654503789702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0084921033533758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.395738531453707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9851798360103643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520854053538831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9878143395925738, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7560897655349134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6260730824763672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8411886232093557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5953763375413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9045103981993006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9017089617525036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5742608434772827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22832294377842455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.458647523518435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.719545864096891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.250956011426803, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6725782624382064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01552059881898904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.305949329504601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45122309699812235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8963955116706108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5086084142102886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5953763375413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1187808295607942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9758934101950236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9017089617525036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1974411389092723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9108371280489924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.7526418992480295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.719545864096891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7205346717744912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4986278623330491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5902026543263096, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8349219156227927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01552059881898904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6260730824763672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8411886232093557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.313799948654753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4755319434847978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5953763375413805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1252652736413102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9017089617525036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1974411389092723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6014669738350977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.676395693713815, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2833722881167867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.719545864096891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9224050256675294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.250956011426803, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7594128306556214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2707805702028411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23471316446233326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3985126099584856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1436487613745958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0312204783851622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7101437468031975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6020485303180791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1252652736413102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1228740678972375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6591811507305414, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.606044431614783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7825246535548163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.555710665575276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.250956011426803, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8924328788305214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0562831254059806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12007495991958428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.856956189997836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1730123686310447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4014405909407175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3857021995407692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.922535120677721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35895812425744983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6872398791289649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.31509256603125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.173984671687275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9450406328682845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8372616987804016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.432855407033344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06818994871780817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07219353695472847, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.231754611647841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9161969256890976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3922595149934451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8372616987804016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5410307014931521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5656172380577502, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4421589323130823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.729181366434389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6587219233000067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9418131900009306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2061027567983564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6098201544877344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4992189989374102, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.785219509220604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3799555184970042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.48949676453284, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.29787095138359, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37985912789441745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9296151096872622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7306879313877361, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8226265063480427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.314972906560058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.077768266982069, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18107415140757077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5951469706461539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04075171724277236, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3689509508412154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1005167694144846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2865638440385956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8342979081130708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6416599891990442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6525787562166254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.861405391230165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04134118249670232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4980959594990937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7134952560958068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15222100671015415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8232839544208559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0011382815776133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8844523637499782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.26896823157242505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7062537638646864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42038251123215115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1309915530104024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8084834178944793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7244902922751297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39748875536892836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.674010204530671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9498667542040896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41867062866722654, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4501307049796597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.558403631827266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7557306704478526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973679328812201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4207216754524032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44021593638667317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4094256727392995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6575868157203378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03558424778890014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5047012989925137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.66781492124062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8259814492162831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.178066020374099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17774133355685395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2184999819566944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0023233368448494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.703354267646836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45333414599635424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.982152506384651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4695203016997782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20271476617170714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5121427429190997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.147824736904547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5142106412659793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21024638911897908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.559893384744941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04334795089540877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8189205118732055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3145691573885492, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.933168207530207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41585902434840327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4618094727916191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2346708830514643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5400243862493548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.2531901785987865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17806600111775078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2445315186057402, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6882595533117896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.66781492124062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7554151576829651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.526403498980292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5968253954156354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5542246877342952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09811232260245428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8079700381395853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1600683757061927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2720137243399978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33448065791531045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25925548703255785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03482071144180282, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2575730161700536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8999412738873327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7980880860255584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.212047910793824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7744751554398821, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2918952385031126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2308159666146503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2784124077416608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42355170902410644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3074315306343944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.394932031302484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9718149626490161, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.936428090003686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2328202807119761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1199134136477051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7764208198776934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18760683395592403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3456529466929814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15996130210241638, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48811819343522167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.825662787146902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973679328812201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8185252500496987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.173103564942428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6379674134251572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24314887606540728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5047012989925137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2832763822364344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5643197938695643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2076177062845137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6692269682302422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.899452918854397, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4417967535873575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09447033471894084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0634107472591294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8830492864697175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24624985163205687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.231754611647841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054227350932754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.726788688068249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6811111949070366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7003966615731423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6425573091590523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07219353695472847, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.50812757574942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.273177304549272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4186733798969824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39027282107789774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9367769750348443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.055574626581337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3686331184989705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6986715259423262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2320760330258045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14641432059322435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9167619500648114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15332146046201856, enabled: true}
  - id: 10072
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.704029204437074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8656872545806589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4632833168198607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40631656490798984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.778516490473813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486775197778105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9967562415084252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9767359546553473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4762887273626504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.011703281462854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5519149624082136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8583045439510412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7136630586798247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.352513692635001, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015408979251250808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12644915536684154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060683276052511614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06614955353974176, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1300824154317852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5786903356174551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2045466228022936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.733361240839218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45874940502476447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11972543381219236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1975732118933235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07219353695472847, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4264772141815016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8069842713116335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.305504308570157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0009348745467737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973679328812201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6177411722996147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21592319013169825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253545789419243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9622027882600779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4687671686962012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7537415370495097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0570868502422985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.149946132794051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44219039184807446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20770563695700506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20943198807907712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5553265046003342, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5972856941288334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1017338569441955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5994360018995419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15563612835794785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7037089466535537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22093799821832488, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4277773271848542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38794409657432877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.116684842417119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9382729684074262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13851554342165467, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3153289656279195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9053738413363047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0870976393378182, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15119459183761896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.233448219325025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.51173497967773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15194794701118572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2913858971709724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7103244818416325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.638628314187945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.373152334773846, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5822663869861349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9489231381736503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11671005347741108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1258738409449105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3123078364151328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38603146271628885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2323695478552794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0000480989823584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.189547469017323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.025645614017151264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35570255117466065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.955036788867182, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6981292547781783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9040261442169119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.044885069587755067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08589137862595475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09542833133573861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9321491184751838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5785348230945377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0747633333421411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2913858971709724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.731121729358064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5049894655780296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8600454156281785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4127159852093654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1076280479847225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.159596916311153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6908389955110498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5597693686950596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5513910121681351, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4302365654935233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48190342379930384, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.266161790267728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44600567633166166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4128069806671799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9267741741880047, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8035071774403297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.610747726691959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11380441346585357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5125651508217668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14544240206224274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6714507354404136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0057936051417542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010116925797306553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09907432758897416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748200687604965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.652805935506718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5095881620211955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6731497407049765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.833469402475951, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4773870618437996, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 10086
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.367272533557013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.283278628192489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4740146376728408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07238566971837557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.652805935506718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0089962863435231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5320535448770882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28607469061018076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.389955949017139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6731497407049765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.949873631085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34234965376161286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6114580810948995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5110287191035376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7907146367368216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6754919149775265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3403878351258496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597597767076558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7621594339837645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5095881620211955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.81236825066207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35349611576298046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.291692696047946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.186213691150382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8587977257090915, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2434162377682132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5149770187004308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2734252203370027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1489259851544023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7442082521271358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9625521330487286, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019136855028292266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.731417955631332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2073770854694521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.505006616650107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6657973791930005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009363353674934793, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9651724414687451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2462737559818673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6972967799805716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2734252203370027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18072584519384938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3382179057513694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3403878351258496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2597597767076558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.652805935506718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9062778610775929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5518203445786765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2044550506219602, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412650048081897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.495156742493973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12162502334648229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.37631316485884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7402983048833867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2995153285250578, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6738213672401969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13216198311351213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15344550879383118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8584581761385683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8031668859537416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45241876019844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29874419743678093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4558777020669895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4796956426633363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8584581761385683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35237503679099813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1478227119337098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.053505001810419284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19223051855733864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29202617955746546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0153391470246773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8737006623376142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5063493723096846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7070157572738442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0330835347637515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.160042580464285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39197879516488965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0322340600893058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.519887032061218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2750867451832727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.504581670616919, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0153391470246773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.018564732628444727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.622342897881159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7070157572738442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2596772333521553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7116126630256339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.046208197905041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8604950431622238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0153391470246773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6748323563267694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8078752272389278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17629343287022814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1927985117266265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6859226531544782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0322340600893058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.831517790893707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.958720635840353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.033792796410694215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8270785416707156, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6738213672401969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.602828458579959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.574457558407006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2896394800993507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13216198311351213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09012751539449283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17308976839395168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8031668859537416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.431246769981637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3522495631613156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6748323563267694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.308104807805419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37086584383567894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.075055892969515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2696051518600895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5234527549584586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37907778062198594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3912613437351753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2739525760053194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8422093788859502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1225098386458332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15344550879383118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19074913008320749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.281571762536221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8031668859537416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.890074247484288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7466330102145079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10929125368904849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5772722970542574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17935395465871623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5844356508423667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13216198311351213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31285654846079536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1784564948813876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6611450240290416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5063493723096846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6738213672401969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020034758206510128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038382877957262446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.96090404215589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24882190563252568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8584581761385683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24168227417068058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0322340600893058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.953317527968422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49287763842861004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0163043654273554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7392634137496139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1632025971168126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 25
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3425074029021316, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.098474992926457, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3339635677200963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8978152621953611, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.21729385703710713, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5729617193967083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8014984932445726, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9711257915672697, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.2697068778483143, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.48424618296503696, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7886705070033854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4025649337935735, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.31195099438667195, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.673391515616509, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4412267612308565, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6289174177442798, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4645528740881117, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5324582741276052, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3522700070936846, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.41065133380333935, enabled: true}
  - id: 83
    best_fitness: 9.901760528516373
    last_improved: 89
    created: 64
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0834065644195277, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7136879284222284, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8302437073652245, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3454552211934114, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5336305166961295, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.46346554831111086, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9504925624277509, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.025037769047653, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.48610636997070333, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.1523997422671575, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4406813358512189, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.109196455672817, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5525038139843012, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.07396537119631819, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.2145315995150026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.34755289521082566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7800442099141431, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6811293026463658, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2327941575582608, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15019859801222735, enabled: true}
  - id: 106
    best_fitness: 9.173092146385407
    last_improved: 95
    created: 73
    members: [10038, 10040, 10042, 10043, 10044, 10045, 10046]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.270920609154466, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7584293134657163, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9613161606771525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2364518379965082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.413067335891282, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11891982013416173, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1146664346055393, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5164993652279583, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.49698337171302814, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.319152493000234, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.513209266420197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1912846176541443, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3196742863022639, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.6268780904329745, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4610846435219404, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7907528766279439, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.005676927922022, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6219788094155292, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.12307994833643576, enabled: true}
  - id: 121
    best_fitness: 9.33166267013778
    last_improved: 96
    created: 83
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1307062159087695, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6592122302369599, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.8994771050804435, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6139109707918724, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.0461601047042643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7120451729217447, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9723294933697361, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1831354069209168, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2377939248909304, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5067200765759352, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6383753456815844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.566470330517153, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7395246597192024, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8372616987804016, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.825923459434093, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5141052351629759, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.11262719861311515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7830978983012677, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.22881013298081357, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07219353695472847, enabled: true}
  - id: 131
    best_fitness: 8.483033559696166
    last_improved: 92
    created: 88
    members: [10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.889481920561217, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5460345853455806, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.4580566009022444, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1117155620916879, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08141431909306165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8807962130183149, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7360576942809922, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5125603762799292, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.11875867937966342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7169626841843262, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.477822305567198, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6204215641872537, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.12073575281212354, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.08849625661067007, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.784181590846305, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.3793689513705805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1508194382961707, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.027061888041826, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.609426693267777, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9736407255748084, enabled: true}
  - id: 137
    best_fitness: 8.483033559696166
    last_improved: 95
    created: 93
    members: [10083, 10084, 10085, 10086, 10087, 10088, 10089]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4773051927832153, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6321226611580255, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.073858356579811, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.228007742724328, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1352459493190258, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.28211137023337896, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9983585381239293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8518378208431132, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5730079671456609, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2092334361062171, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1217469689637316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.813391904264603, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2877504748075771, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.019136855028292266, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.959660529069798, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9942159196051663, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.535376558330253, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.442023446620647, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9011119939652942, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.42524313438637573, enabled: true}
  - id: 140
    best_fitness: 5.631521276427977
    last_improved: 99
    created: 95
    members: [10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.9241680100540757, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.619112180097237, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.7019830858114395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1831020865339112, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.8512715035730007, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.026727019290833248, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.20083798123106067, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.577116138407683, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.064197037004569, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0099932919763384, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.358175886223127, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.487110444399507, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6760336092672303, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.4646840549945095, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0284055682273636, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2654232135272297, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12358497248383249, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.032243180993221, enabled: true}
  - id: 147
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10039, 10041]
    representative:
      id: 10039
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.9089501732404037, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8361941174080325, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0545558251916463, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6177829342252799, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.42527721626744597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3632504732571227, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5644207184996163, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3373216464086837, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0999260054625735, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.11372126137718663, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13533604248277897, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.9318326272017963, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8147069241939748, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9051268693127446, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.294192564226147, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7883352108730584, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09249226852190057, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6137085886778622, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.186161366106362, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.42022134036610725, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1370
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9988441295338903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4178687716369005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6526046012297673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0888709061827186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05926719776917236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2957373547873511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14828058876823796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29501676178014913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8168570538202993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5591560069243806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9538617315619322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41563148615589984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.369380384564632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.392942430875779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1020059246482181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23049316042119627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7651019166430835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2897383532469875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6267202776920853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4907327705071943, enabled: true}
history:
  - [0, 0.9550436630060014, 0.027169470649466322, 0.1344560688573695, 0, 61, 3, 6, 20, 0]
  - [1, 2.4332776570535444, 0.04212969266989451, 0.26469682969592606, 0, 113, 5, 6, 20, 0]
  - [2, 2.4432119412436633, 0.060968739699438876, 0.34882252374363826, 0, 244, 6, 6, 20, 0]
  - [3, 2.4432119412436633, 0.09018261962996464, 0.36960045803228525, 0, 300, 11, 6, 20, 0]
  - [4, 8.677460629166427, 0.8122109165327669, 1.7107210398484411, 0, 430, 8, 6, 20, 0]
  - [5, 8.677460629166427, 0.4872922349327351, 1.4115469327696768, 0, 500, 5, 6, 20, 0]
  - [6, 8.677460629166427, 0.634621696495123, 1.5114966543538992, 0, 600, 3, 6, 20, 0]
  - [7, 8.677460629166427, 0.5371634099364155, 1.3982735644439555, 0, 700, 4, 6, 20.01, 0.01]
  - [8, 8.677460629166427, 0.9080670456078817, 1.7049283143711895, 0, 800, 3, 6, 20, 0]
  - [9, 8.677460629166427, 0.8976699671691121, 1.7848598220425407, 0, 900, 3, 6, 20, 0]
  - [10, 8.677460629166427, 0.5958048170602628, 1.5108104142118952, 0, 1000, 4, 6, 20, 0]
  - [11, 9.579316562654386, 0.9053121439763941, 1.9921035864390002, 0, 1111, 3, 6, 20, 0]
  - [12, 9.579316562654386, 0.784304089563999, 1.8635150309145831, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.8198012213707448, 1.9224821223408997, 0, 1370, 4, 6, 20, 0]
  - [14, 10, 0.9157996550256349, 2.071353871865059, 0, 1463, 5, 6, 20, 0]
  - [15, 10, 0.7199522396946979, 1.7195135505896098, 0, 1551, 7, 6, 20, 0]
  - [16, 10, 1.14678570114265, 2.171159372006607, 0, 1635, 7, 6, 20, 0]
  - [17, 10, 1.3035884979276313, 2.6101551258077906, 0, 1732, 7, 6, 20.01, 0.01]
  - [18, 10, 1.3913903052136283, 2.873918921199379, 0, 1830, 7, 6, 20, 0]
  - [19, 10, 1.2814172124813288, 2.4135173715722846, 0, 1957, 5, 6, 20, 0]
  - [20, 10, 1.3747576551102991, 2.522257652521225, 0, 2055, 7, 6, 20, 0]
  - [21, 10, 1.4552549021093037, 2.700683865477598, 0, 2143, 6, 6, 20, 0]
  - [22, 10, 1.2665140643327346, 2.367769724563019, 0, 2242, 7, 6, 20, 0]
  - [23, 10, 1.295463409837158, 2.8105520231869168, 0, 2348, 6, 6, 20, 0]
  - [24, 10, 1.3116759780179186, 2.697466256917058, 0, 2442, 7, 6, 20, 0]
  - [25, 10, 1.229167146902137, 2.4942257998818214, 0, 2512, 5, 6, 20, 0]
  - [26, 10, 1.5816635809674326, 2.859581481553273, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.322002869365344, 2.7302705097084585, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.1394171573126763, 2.690171022957694, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.435497011026925, 3.012880791809288, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.7878082685351904, 2.8440453805650736, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.8650007430218718, 3.076388208232624, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 1.315017039984763, 2.8353043667498516, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.6821823813332029, 2.833228128175129, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.7272757333688926, 2.8520204076625535, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4216581808124191, 2.409362533673857, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.5417529101411451, 2.491241881103302, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.0088534470908601, 2.0437063623535274, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.3985148933429121, 2.5168527148476096, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 1.5401000146243797, 2.6509461215450916, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.9181580378626157, 3.0539957917604705, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.7168046662269745, 2.74837113380031, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.5242527529554593, 2.8768302926271114, 0, 4251, 7, 6, 20, 0]
  - [43, 10, 1.0649081976542396, 2.4113935063115424, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.3736204026865675, 2.542321298364966, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.6737113601078781, 2.770010808205473, 0, 4500, 9, 6, 20, 0]
  - [46, 10, 1.665305203517427, 2.717037133639441, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.720583871290782, 2.9412530930094802, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 1.9281936119994187, 2.899360983570254, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 1.9138353082701332, 3.066655983677507, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.6093265201744942, 3.077693727155235, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.5738601063736735, 2.8885922978565444, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 1.676535226425203, 2.8396055510342073, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.5414902664895294, 2.756387353830193, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 1.507907490413083, 2.5850553709029422, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 1.6651817249828047, 2.9036439488311285, 0, 5507, 5, 6, 20, 0]
  - [56, 10, 1.1098702032842203, 2.356575983728104, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.7112691291091635, 2.9140884527018054, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 2.0704574732983625, 3.300247285224266, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 1.195414007958702, 2.8225655566150203, 0, 5900, 5, 6, 20, 0]
  - [60, 10, 1.5316177823237729, 2.858481898987493, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.8690906902718825, 3.052740520377007, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.8789650924960128, 3.31452445876474, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.5139261291119148, 2.806402976510378, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.9157104750324216, 3.3412517980597873, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.9491863879459828, 3.112900045787269, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.415249273401935, 2.67532707627977, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.3647003636057897, 2.607314481818831, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 1.349787123916158, 2.7307889120453197, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.2283511321396816, 2.405877520144069, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 1.8208998086499781, 2.768895338275047, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 1.628319484268244, 2.6565944615197155, 0, 7103, 8, 6, 20, 0]
  - [72, 10, 2.068958472619067, 3.156875721977695, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 2.1884698178607453, 3.319997588661584, 0, 7300, 8, 6, 20.01, 0.01]
  - [74, 10, 1.4901975332223598, 2.720465833653946, 0, 7400, 8, 6, 19.96, 0.02]
  - [75, 10, 1.8490107421537834, 3.0083537225126142, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 1.5424451255190121, 2.9016940393028787, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.601884883096836, 2.7993356718242306, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.8492081525022248, 2.9755341213969944, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.9197499344660278, 2.9863485438978565, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 1.6474463287924248, 2.736890242601845, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 2.034664729677697, 3.0436622807111213, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 2.452170687571928, 3.3944792093432796, 0, 8200, 7, 6, 20.01, 0.01]
  - [83, 10, 1.4905125103700578, 2.616596327660089, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.6629495948147843, 2.795668419804544, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 2.1671023405869314, 3.230733849836588, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 1.9575658726228442, 3.0246652281803645, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 1.7557137146677184, 2.9249023885451306, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 1.9130906407170927, 3.0993802782779785, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.686115302493592, 2.8891440743895394, 0, 8900, 11, 6, 20, 0]
  - [90, 10, 1.6542947058600705, 2.750250978830301, 0, 9000, 11, 6, 20, 0]
  - [91, 10, 2.207721029980108, 2.9146692432363173, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 1.8912841719321676, 2.8522720330336986, 0, 9200, 9, 6, 20, 0]
  - [93, 10, 1.9935191430438888, 2.982209087199033, 0, 9301, 7, 6, 20, 0]
  - [94, 10, 1.7254513546081203, 3.052052183985563, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 2.3352394470366744, 3.32264015214714, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 1.5672690367798432, 2.9486948448931742, 0, 9600, 8, 6, 20.01, 0.01]
  - [97, 10, 1.6967960361121326, 2.8189335364287333, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 1.5320143766568106, 2.571291457567323, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 1.6890487330914379, 2.821481825746215, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 1b2f6f17b91cfb20
