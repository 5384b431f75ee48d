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

rng: 11088614479674317533 10280468855365331569 2186387774739914396 12566678523053059690 451843759767038133 17193119615364911680 5912358017514325999 7035947251888772081 7960725980997451533 12460159168421618178 9089355395164269928 9433711845882122364 8444053990277186640 10853860573746384684 17066215629290927853 6322436997354539301 16134142267462126403 5283704424857394425 2328488488551250947 6853614449231508789 15460479866059134868 2691607066906503726 17544590716556110511 8992128795826678800 11872214074843902766 14364276316082837576 4899989467220443094 3082989785303946126 12859944297368464337 18190385407472831539 7933065539928554720 9048825085099917990 12399688830526325246 7085266012043191214 7951152528825323086 9496781007642082500 17030889276122359058 3544171208118850920 13771389878617494121 7498728689002643930 2218262263494978878 6185773849934758810 2878679570366236534 5581783154763997985 10560290632802720924 14166047538605467971 543920383613524550 7095566526420934751 4502220555130187684 4711459251786348407 2954305261916847317 3935140838002704775 15752930289411852923 5941710546658272156 1668398490785209298 14945557888137863007 2148495788607505921 11560299388878471323 8209731125750523233 5562176303197013921 2640146498087246543 15379598382522408797 4630855647660529505 16827096280487026669 6688924581012329900 1228990465055600669 412703903389365595 5944506138879208145 5416797361073249916 1522232565931020349 16110168289958384172 16671754664142015790 8253554462565776688 7589458873726336212 17160762318635759990 3231782783518533275 11835915962431235604 15877846479793868123 596431216277461137 1405296654908497211 11990439318236288495 7580608280289693712 11803478728909539763 10344481345470990873 8778068184625818078 8998460852921264960 16180032269501196294 15199729659369871891 4401723294504690573 3663416455290571825 10318467626549273574 10307229941503890384 8878757139761918093 3636264600840403535 2149289863312390564 15566713370350210878 13355688554517088548 10083834228905694768 7480134810068295306 7066949472955686168 11241779157229193580 6621260165728586287 7260471794021909977 6471721950320434678 9029368254955219520 12159697270193511669 12186939100717713116 6351944607227348559 520762940660572666 4279811726771779313 14246701196305493805 3617792195318983926 7335263671556923593 13885103521150987981 4371517138534562494 14191514705444415309 17682979328568947297 17325681196933372405 3908566910697825592 1042073687134252169 538403138996590649 4867487360878512403 13942644365487844436 15182866772621425133 13903813885038480460 6969033110890630181 15155361854141070248 11728592787659008258 18210735915435922065 5101474832976870416 8406929809001541660 8843304035731111632 6935086529674299752 17785370790915166938 14942546247407179100 15883168113603718298 6059983268623079336 5622867806810632379 7894259168986889337 1452148162149945716 1188859436174120497 920388469209946163 2478865176787418866 4493965784399703822 1223575239357664599 13613731024511582091 927343990027919723 305425585794073498 11934738911310146258 15828185997131820596 5800363048519086172 9834147664940484641 17601813047505278766 11808017390912405702 8590129211812882345 10063542075202748985 16924155223771090945 9579207992963018894 7767747835200705969 17780564458727984076 749668604774510894 16369151202286650446 2253539294428581945 1736631457429614489 15732583384579056977 3497955601307859091 15941774243627752170 10081336450956425001 10004424347240193685 10746974935817766420 4769827818065943400 12330174962192840871 17025930568107677240 6244028659895597174 13346533474998707587 16556499495326310392 7042135839338876030 2122643194613390249 14905837797997007552 9256458327995532675 13580800181350105464 15185893511695528980 4341319123486243902 14015575905776347567 17750406793812988487 3230310546168756534 6016877411838849789 1306783527850650721 8939517759478720815 8958505326775950495 12558973833271105856 14993861302201647978 2969360170866900708 5295857438571213827 18393464220718694937 6939509594003190084 606355230724380926 12247288387224606464 9678973434879259437 9794622628646817235 7800136758297195820 8163177429840688899 8477498652538437837 2796161518335160670 12761383663245932106 14067543521968259835 1298399210648224775 8870675212169478738 15308685912322866737 5424132621940754301 4935447548414312137 11877655686987720548 16281929262794894542 15151027922287135373 10586032778353992207 15314825682714786003 15717806810716606744 6139908979174476495 11886771718721416656 13869431756518209653 6755619171454231348 16446442657201322662 17391182652861032354 17409254954470420884 5158431717173190860 13116351292231325269 6600877465595673024 11443868295007669004 5975782218461341992 16555848213963705518 1382173753518386925 6840567956260681535 9515797492755335236 6221600859436961208 1889973420684864226 12493467376630638442 2602915635919567388 11896378814472272558 11555956517957157908 9061350384862795649 18008065200563377533 17036236116180994835 8799761659451446384 11362720081722723450 12919510378210982171 17210668727596148823 4606717074370761724 1639155908356777492 18302856599044594250 15788165566428896595 10487750014693794201 4899035521071367472 8506267538897467366 10568964145467165111 1250191685031183851 1378686096005260339 16234358115117168174 18181468724147291838 13756572118439431817 8474124592898263330 2491568673234730674 1315529229197710391 2464415262164178832 940849012180394510 5265042515241067044 1380217084410666521 9675814620777801055 4448714272053164302 10441149740585870351 13295315434837337755 12055133377424724435 15895309692495112433 12381267008531437443 15706830447155522362 10766532953392784866 4906903052428128311 15743122933622787711 14886102849970352355 1677520069585136190 2094920130920944343 5728141022859317337 10216843147401997954 17254320556333110306 12346885853683054487 12770038564973763800 11683579959409092549 8236582643625305638 17288563667037053487 3994710858803974659 10636836783639408861 6512033374069467315 15694705684698171459 955978397035219467 2084899919330703746 16276455695710949863 16237111842583289883 5606473125694475936 1094341999633711707 6725429894103472805 2047075753523380729 13529141765119812223 14303798256689057478 16707696770946190672 12432064773357938815 3315181664044517396 18202727589753943576 13045451811215194483 229384137638528987 5428457366900388395 12141365169617692642 6906694138483053048 257670017994233534 92
next_genome_id: 10100
next_species_id: 191
threshold: 6
innovations:
  next_node: 14
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [0, 12, 29], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 27], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 13, 32], [9, 8, 21], [10, 6, 28], [10, 7, 23], [10, 8, 31], [11, 6, 25], [12, 8, 30], [13, 7, 33]]
  splits: [[0, 6, 11], [0, 8, 12], [3, 7, 10], [4, 7, 13], [4, 8, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.749917413682912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.682791847198647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0522456536863789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3979279437594303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0244705659851166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6759472916168652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36691625754344637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10349800020278321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5013477763247809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.4924694916487375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0818735365964085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6930861150441485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.438376234475249, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8743204510827077, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.458927292677276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3911949383386706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9793525841041436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04044576922531595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5301476530566185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.906942698727295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5209266570181175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5375618353558176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4945763627265176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6401584224701053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8702131747903012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6342671150627566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9035464778577396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.4924694916487375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.9459009955567144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6634244190738399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9880792364863688, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.7469726554131109, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.188306813020739, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.58414344162084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9623847913085686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8307046066367948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9104303246920994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.760785442295433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.120918958274303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6731659627280187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9652010597675036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.9190742414115363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.5777818054904901, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1277540435240534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6999585584663022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6809218052289854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28937112946675714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7783829375483339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7430865318957622, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01294893409021669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06858493657391579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8067665804341165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.42710639026607367, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47692142761730394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4202795389275926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.459963708059358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4252015672055417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9903124345138137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593898732413018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5615692174189532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6227928400366576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3860935176710047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8067665804341165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4377456845976928, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1553407817188779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0522456536863789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8904106788991566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3361891622043025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6586489543047012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.808854209177756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.764641166670482, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.073822718192397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4510352245605687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.188306813020739, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47692142761730394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9573421126989534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22916514182854125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6423621198781575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3626524840474101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8213371997127243, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6227928400366576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3860935176710047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1055294182139854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9297753233184842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3875929577331154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4829221970024564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.7060781420206872, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5971764670187224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7049438761008595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06893507601238136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6191485742314436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0522456536863789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7384773794854997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8177076534716385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.8577223236313802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0244705659851166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.313106327166817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3361891622043025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0959987165636809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9035464778577396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.381374604315562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2382821788945474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7433803427857666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9490061603991962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7639199964447403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.037657925601918, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6992921116600423, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.3404931710013432, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2604286044542607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22916514182854125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7524162509058527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2979241316231645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3768051925421536, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6569092974589847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8383040185948158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3860935176710047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4214826144396276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9297753233184842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6039723759213482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17868552754348527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4248610405537034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31455635979973584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6966563641583063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9084139196703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0959987165636809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.120918958274303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9888889002926966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8067665804341165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5208358396458976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.093653372476935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.02196425225354287, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.27824337303524294, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24714270000301097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.575302375580515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.885385920711835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9951963325451996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4883862272269963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8555543007635733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2171285475631373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5303130654481978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2604233048659217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46537760874179346, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 2.1700946185476555, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32515413162809104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3473757814089722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556400542500398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38371685147960544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.703666371943661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3938989349230937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9704518907430566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4763869010903743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7093735325407962, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.68706214369994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0205782133456163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1610078759766227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2189408988675422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5947686731860649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1778225750974587, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1426690547853333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9704518907430566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8629426243697711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5540307190848326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509381423843587, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4716374675708814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11251458642320308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5892789812487577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3461133345884773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8929126093109456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5303130654481978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9276275176928905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.242993970478384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7786898198324366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16395875207319974, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.2039056402069193, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24714270000301097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7170983311624568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.622314435708377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1520861707341843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9951963325451996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.018337380970568806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4763869010903743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1436193719166767, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7952819622170129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509381423843587, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.0997545316015165, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5035383877605488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24714270000301097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.023736156878445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9951963325451996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5534979566467877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5303130654481978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4763869010903743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0424116030715895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509381423843587, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3333578953104658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.326018657061164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7952927376100347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5818953615053166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.695467233640129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5771707345910764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2953135520416144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8015439190192694, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.2039056402069193, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5128906170938026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7734109231453581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24714270000301097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.380725212979228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.114290166513282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2117324145306445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4281547612291876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0136546558892316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0683088060413293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9988053603160358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32750758161511606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4763869010903743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.420417585414293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4000231225553079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.532172662322529, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7919577518990575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4965200636808875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9736814808776413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3791599796711684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.453445346947066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2953135520416144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8070372933539811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9706661227762766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22689370147601756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2985076670034674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.013808959988361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7852495128395364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4657743069745344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: false}
      - {innovation: 15, source: 0, target: 8, weight: -2.6648433387568318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5789692983017103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.344250330760088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 2.151347094784748, enabled: true}
      - {innovation: 32, source: 4, target: 13, weight: 1, enabled: true}
      - {innovation: 33, source: 13, target: 7, weight: -0.058884988328441745, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3439533330571734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07719234884849002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3946352165369402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2592108586126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29573791050998804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5075214919829416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.344914410809827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.8866855927413957, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7529729680022612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6923877495205981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7833005310666232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20601068953189117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.82454413489977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5952762480577074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.058884988328441745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9001935836544964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.453514065907271, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7120942822973313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.50552833337833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5081019097258889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4242945470606013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.326018657061164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.945094728479509, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0592703679985473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.97180101974672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10263013037460805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9360097608106437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5451465396183557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12283616254996355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6923877495205981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9891664753235336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9350276814390321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19987550305304969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6020077923355287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9446153379214425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647633917167362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09524528014910681, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.4500248761452033, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.98989220725004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5454285845783642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.080470982622329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1610078759766227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2870407292395563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09748553722318815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1606800035355658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0652044987248734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4258193981114802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8695493492500839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509381423843587, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.7122605250235858, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7431625846810959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1973497552348848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112116704303347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.733914082174864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.898292063428785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34179294577576114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1082685761170272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2001278752877114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650217425694047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9704518907430566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.260727970741204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.904125504962401, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3789707604691891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.2039056402069193, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8109242938535752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46343822565427384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1184056583220023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14979604364266041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2459296362075452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3938989349230937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9704518907430566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.494503320969187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.460961417220353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 2.845322813019789, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03495746153413071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3837909518252092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2831990379942935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6923877495205981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7026140708506832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7213106145587553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.326018657061164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2925789003223276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3437195199013219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5125958789058815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8639296215022758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0507183940641363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5628685068565515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6870497814887644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4946200349341796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.2039056402069193, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 1.6438614128354743, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678681133111343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3686863896311695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0964380145117022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8253754394845176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6389805624044429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.794140045447765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6555584708531874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2083711070596173, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6978582789482143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5180197999644194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9671874440641117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48598667738376045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4848989494058369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.503545569596228, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2179635029984568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.762340967102397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3505378951175069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2670721971638774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.021709707372639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.274513381935531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8221551136881631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6149325927473681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2965840897677736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6850554730669762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.279901101458662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21041491436063917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1715166401445791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40145823057843333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7238546778947964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4499177809052495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19388409961712827, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9747709792507436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14439386927436743, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4376603520402465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0459663335591816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8550536346379736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2832313089555765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.623361964709378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.867806748309699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.7215147270990763, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -2.8430471179412264, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0459663335591816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1774114099365733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2360540483361686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3890796142055053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6959914132642164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1972366875889788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4480248724839969, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.3704730092816237, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -2.8287151808879836, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4046898854881618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7957764074169162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4047803322065953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6749175582314003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25118357740405295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47306133393828464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.344303971662627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07628081906089446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7900744351865416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7770254843270157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6457128139246158, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16939897189719721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.236822567857195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1821700873789296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8594160841032275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: 0.11963313219087368, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1832722638612021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.393168820020319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4225885236777749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9373164767721992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07135662468070172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.192739821363759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.845299554031657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -2.8413544239487987, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6779227862912132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9658467156434707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.343333322562476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9843794029380952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4417272490251781, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9240921873429897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5522201321238762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30827769580499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8864455569455048, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6757871004418868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.00481792469453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.40230430226161285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9501497985231255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34657035569458416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.298352182635399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0964380145117022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.885554038671091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7844794200888177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04025324043505568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10335405116547922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.794140045447765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3632154403545917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4760416942047998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21950030949912192, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9590877669712436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1501794440594593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6167132525878803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.008420172680352223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.029188343465954114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6834728205842178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4676200794315672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.544716685829626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8276098442116435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9839102358709755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08904108192791213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9463329909996854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8059779874373901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.008949106801776241, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3674801231124027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.8728220021580957, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10473784361589744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5854714315523815, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0627546936352013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.279901101458662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6961049531704921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0964380145117022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.32034685347131825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4022841179290598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3310178298135678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.043670136531522075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.794140045447765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5104237746036987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.408883078780337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0459663335591816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7856154402718659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1774114099365733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.112841361605847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04690368882653656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2482211345365326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3006351270303114, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8763193481443132, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6852648934428117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8045359876170529, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.350400173611682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2914170839804533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11784768125899045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2952571181981182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7001443737417408, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35966074923285474, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.5635186057301573, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7011503434104693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5058701676334172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5597950957692543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20676635435487925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05988798223327085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6082883836705633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1453613570094463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6779618774143485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.433591016958486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.4902765943813705, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9351457458432986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.265067739071164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1774114099365733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4225885236777749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2262523755593246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6004545142241591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.192739821363759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42605850641934706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9841472594464216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.526535796524833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6077617238722216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5354180202602481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6354966258461872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.279901101458662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23524631893946435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7157611619759994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5484933826749588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0964380145117022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.360294373162247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.794140045447765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06384737955028841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2985374074130345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.283301147546366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3381953377571782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1774114099365733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.309902172502358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5533762750882623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.192739821363759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236536420477704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14736022147315853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.938377086479613, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4410853554127847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1652531623759452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0362633873843086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.260766725244244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30422019143886275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.947621512718981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3667993245664545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6571636455863117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17115175568182336, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.379724677370887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08691377480933637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1833883673547274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4225885236777749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2663998397389276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32774325037533203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7597139787645135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8407850239520946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5127624558885162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3223141363449555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.192739821363759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8762879510545245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9847304693591143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -1.3518215150929753, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9147533685102669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8982634949854333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9982532824484993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.076397772454353, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5924767943716824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6603548293440786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8668349963860369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8751523976990784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8401989459747803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3799040144365748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2598170180286186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.255636535629557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6804776341277987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8577527272482217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4942391245315025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11982695073275122, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.161591865686657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0893870468048203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11600740615436206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9474895313109174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012162971520784077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6482179187195469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3240250195692616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2481027778473304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37990287284819924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6300085447767405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.17837821209893845, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32289121895190565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.089924135296953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5168313678532424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14910054780184512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.30932020918323044, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8457343085239386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8647050677424724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5953949573543067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.890604316678071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6551364803768043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8543070656351393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.538962303409802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.355769303409353, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3233967658167824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.298764193793557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8644649639188817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.582144597942204, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1649765144976127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26647937671698085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.022798674647330902, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5242989448660018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20108904901877261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8889983849015226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4234746338913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5206606891132446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5688514047145654, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7348269821218312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8309372737009153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4026613465559489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9759629056085386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7254931502153674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.393656451394829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0018863363452494286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6300085447767405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.13429066380419474, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1116920077852082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4653082781336446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2348243251968347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6947518835706172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036046207634082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8311721463315913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7372015820987101, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3816066107154672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07646334848300493, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4500109301341455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32289121895190565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8630763644886748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8326932408639902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5168313678532424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.15448984017588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9698708968638181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3490086496549054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7569059264216597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3984824821807147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4216240787443001, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6460831243595395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5003218767429278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38670301982323635, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9033190649159122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.066474776055004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21650364099548278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0340549174873206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3100992126882423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8862718244986793, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.529333182991663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8457343085239386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06501004078288977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32289121895190565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1051024391072235, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7804771778565502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0496782831785767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3984824821807147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38890539035467026, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3972972572291191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7644107772094714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1873520928546148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0689922023818257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.271373303414028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37452017532002346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4727720566570559, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.282865604164133, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796524405591724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0893870468048203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.252271939528931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0255912118141077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7254931502153674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580032338497253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6300085447767405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0057176743016183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4693314785546794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1151932749587163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8068615469301309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7027747945845573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1283449207908975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6801936910529915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7336249912856478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13184214119551196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8145141621344243, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0699650166753747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2846905027678326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4407559344937404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2624430267717075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.036228523294363935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1387533108291419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.890604316678071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3615332723449196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10092386866918233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9860421300102016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2965295960708294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2655591928340753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6584021614446006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8805654826952596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.0299059174196885, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4850890407988442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0893870468048203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6471119802024545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32009319210699383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.252271939528931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7254931502153674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2914664899995656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.644705576812426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27650894258459613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7307056255935185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05715598871820815, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8457343085239386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0415050219438964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.173418126910543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7005211748904908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.0706351102662286, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0893870468048203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6567209920506882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.252271939528931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3016040029318419, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2611192857649454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7860026683021744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8227413641284831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02557284185465747, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7307056255935185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6300085447767405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12253015834743203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.067525313435896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7085590294464611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7146075214685228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.877829254394638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.071859578381257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.920372377034053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2032493055735753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.772271865149565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5278237645425672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3914115484075702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.280489335910553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9856029047793027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.028174987100313742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.821061338392046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3460816337245364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.33143406223601124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03886418528709967, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266965606684274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1201635103160972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0652262839507498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.8457343085239386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3140184228154176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8569976322731082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32289121895190565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.873231015245266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5168313678532424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3556360178114666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36220269176815933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3490086496549054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3984824821807147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08037781714217682, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.9028433415907038, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1576919634749339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9304466517014478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4407559344937404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5319092973418185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8824539129864373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.890604316678071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6551364803768043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0725044645553155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6444047967680961, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.189794059450501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7483030013850979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6212375125914524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20239141116462178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37856693654657075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.13176228573889626, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761037293706081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0694115172078075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8991217797439335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3113628613594057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761037293706081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.975449267558127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20404823489613927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0694115172078075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1889450865830824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2889039096893278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04638055694156917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.400043944983913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5443984902051384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6244562124929118, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.6342690003476654, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8581845084895597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29908038430796974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007676238818350445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2690827298650713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.072324793899985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.16766411008459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1226536616373233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18153491682018918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4721200675768147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8593924312416621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.601541419037888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2835266573580877, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 1.6893403526727637, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761037293706081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7848945669809175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0694115172078075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.039208464799878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8991217797439335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3305794171185781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5578710070431039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.526302705787378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05356347319658844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09770318886495222, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7761037293706081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4951917025185453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0694115172078075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4388158318121329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27891088722984736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5370459792162223, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16679235771428624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3113628613594057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34809488215260187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03216908498198881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.195841786713689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4828522850407335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7600494199714163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.162606383265129, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3113628613594057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8262947063667148, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13452873589727254, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3737456537233823, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34809488215260187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6341561410002796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.195841786713689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3153689827060093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05981147371896639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.221068910357525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4752318426399627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8495975776343625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1510511715587757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5072543069759982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1331977197847838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8222015762051056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.02810971897584963, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34809488215260187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.139015794256956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.195841786713689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07763791033753328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4225897337234874, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1209834962805276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9428574909561482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9779274194676564, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3737456537233823, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6906304499352901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.752882052780493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.195841786713689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7608259789084553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5855852937790436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8685205428598249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8177732619869289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5153372327928243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5386550669448273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0764794697284723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.976744873397724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.801689157700673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1253766304026795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8097344766342289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1379411692580743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7375358541754152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3737456537233823, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: -0.457046544613001, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6341561410002796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.308115304787323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.087486903432338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3951370701036243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5981295959418721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0598321276582099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09821239756635247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31230734385944875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6335158599942021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0832327571480973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.55945804647871, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8581845084895597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.004890397559124016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06577366590490687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.846269460499507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007676238818350445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7352846456640232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579375062389843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.596249325198146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.544860935613042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42522870564677845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3675065919109439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.5718267221762003, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8581845084895597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6530431456921544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45312858886527274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7780741744640655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.007676238818350445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5602244944528658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2878643647887484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5635630727201075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21838439539539722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9895942063328098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8593924312416621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.601541419037888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2835266573580877, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.13854086554460338, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34809488215260187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5648905658905046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2990384433360401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8991217797439335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9391994538997024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1209834962805276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3113628613594057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0363970948280519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.62093193503785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16311204600257412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.1611631835496945, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -1.3135558293140015, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6341561410002796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04204456179904992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.139319635721388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1331977197847838, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656301932126792, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.22091526206844386, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.3416083659509289, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 10, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8581845084895597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2335498867394032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.88421204016871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06835482624961622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3087538283504748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3871731905697273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5602244944528658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5635630727201075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30039418520953676, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9895942063328098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.525627747216619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.601541419037888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2835266573580877, enabled: true}
      - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
      - {innovation: 23, source: 10, target: 7, weight: -0.13854086554460338, enabled: true}
species:
  - id: 134
    best_fitness: 10
    last_improved: 98
    created: 76
    members: [10000, 10001, 10002, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10012]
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
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9641121573329873, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.402096887992013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.3979279437594303, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2391442823347332, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.3006238856488648, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2770657459443721, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5451694763845087, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.34423035346384834, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.475344235465276, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.0285163245373807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5488482855884693, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.0209890292622825, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14348332262388008, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.073822718192397, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.13124228651435765, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1406194927584266, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 0.595625207023476, enabled: true}
  - id: 145
    best_fitness: 10
    last_improved: 85
    created: 81
    members: [10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7292920092494681, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2773534321374602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6007267973589787, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.16013036353399, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.031135409317702, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.46450760337846697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2216326445963266, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2170489971594476, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.1216053055751774, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4896376831570062, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8593407772102781, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0099686405018369, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9864419980561283, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8615159530707777, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.224098881024428, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5084199226560773, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2471944385794669, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.43160791412776434, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 2.8910641500575243, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 1.243985988103384, enabled: true}
  - id: 158
    best_fitness: 10
    last_improved: 93
    created: 88
    members: [10033, 10034, 10037, 10038, 10039, 10040, 10041, 10042, 10044, 10045, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10056, 10057, 10059]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1830561893479388, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2553133940935039, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8354712047427513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9469513805825982, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1549031502101816, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6061440188380374, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9309060225308208, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.14441692631734604, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5800616507002314, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.2171954061338535, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.761279361005194, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6458363203248605, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0992646437605254, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.78889307796305, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7199736829738776, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.036543239246869086, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -3.16671358327768, enabled: true}
  - id: 173
    best_fitness: 10
    last_improved: 95
    created: 94
    members: [10061, 10064, 10066, 10068, 10070, 10071, 10072, 10074, 10078, 10079, 10081, 10082]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.171479949610058, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.699654326596152, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.42528270001750645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9797560973648856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5888003893208784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2300887485258518, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4133086438928588, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7508716464134985, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8086333053306123, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.087697648220622, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5159416138977864, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2393707394973337, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4138177387883053, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.44626122987102756, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6341472191288131, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.53355359293686, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8958375413588874, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6633988363359435, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4400287263578908, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.8894837121118635, enabled: true}
  - id: 175
    best_fitness: 10
    last_improved: 96
    created: 95
    members: [10062, 10065, 10067, 10069, 10073, 10075, 10076, 10077, 10080, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.013585493490338107, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8117161101398882, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46339194283572477, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.9568712366114567, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19990532483689102, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.2681069818095754, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5509608163998685, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.6307561402189648, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5689807422637974, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.578566528442224, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6385867438129508, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1882115161143534, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3502250565667374, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9394702814094256, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.43491007439905893, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.6666692394102318, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.20301040379642676, enabled: true}
  - id: 185
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005]
    representative:
      id: 10005
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1277540435240534, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6999585584663022, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.13997020857922182, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6809218052289854, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.28937112946675714, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9014046328947376, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2610139539274274, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7783829375483339, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9493703802872326, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7430865318957622, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.01294893409021669, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.06858493657391579, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.587118094615133, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0145199025325111, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8067665804341165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.4105736326231666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.152243623992582, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.42710639026607367, enabled: true}
  - id: 186
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10011]
    representative:
      id: 10011
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2604286044542607, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7968109886882586, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22916514182854125, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.0763652469637575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5531992539468795, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3015859914541534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.7524162509058527, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2979241316231645, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0107757342623205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3768051925421536, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4024909606928736, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.6569092974589847, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3186425263552364, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8383040185948158, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3860935176710047, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4214826144396276, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.9297753233184842, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.198566375499188, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6838297582165473, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0826965608811197, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.4314846424972165, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: 0.4532674356992662, enabled: true}
  - id: 187
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10032, 10043, 10046, 10058, 10060]
    representative:
      id: 10032
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12243395780295674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.295407881275007, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5000033272349912, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7490136570273827, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9853579588760242, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.24024408813796685, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.900166785217935, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.5234387773053126, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8542105334599559, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33475145881790086, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.3076794883024228, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.19069926521895053, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1519048599952497, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.002197859246815259, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.348446411665226, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0066081735889494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.064722727867518, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7111224099596231, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2499229098705796, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: -0.8446828000588291, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 188
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10035, 10036, 10055]
    representative:
      id: 10035
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.48598667738376045, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0738440293191225, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4848989494058369, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.503545569596228, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.13109627381054, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.004590586856244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1919361840797205, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7936708253038565, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.2179635029984568, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.22761359895299327, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.762340967102397, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7071129474080289, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.33911252558053295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3505378951175069, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.27479708735682995, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9154871887347491, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.22977826265505774, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2670721971638774, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.021709707372639, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6891628341840079, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: -1.1278355617667417, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -3.065556986271826, enabled: true}
  - id: 189
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10063]
    representative:
      id: 10063
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6075795094183083, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3799040144365748, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.38491182767779974, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.2598170180286186, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9101662707046458, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23464876566261883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1362917759133173, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.477393864337949, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8953899955616988, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.255636535629557, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6804776341277987, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08731020095517417, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0595863763434603, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3145211118260905, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8577527272482217, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0765868515443655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0573366789239045, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4942391245315025, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.11982695073275122, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: 0.5248758180271695, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.8920047429518105, enabled: true}
  - id: 190
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10093]
    representative:
      id: 10093
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
        - {id: 10, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3609308692638348, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0764794697284723, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1305761019872742, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.976744873397724, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20598494411850288, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.03516239092851181, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.356856544536232, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2057384458501021, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.801689157700673, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7715276085854594, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.555078646691292, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.1253766304026795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2348396315934345, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8097344766342289, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8388148382407405, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1379411692580743, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.047640949983076664, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7375358541754152, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4432528935027057, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3737456537233823, enabled: true}
        - {innovation: 22, source: 3, target: 10, weight: -0.457046544613001, enabled: true}
        - {innovation: 23, source: 10, target: 7, weight: -0.803107125663531, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1345
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8917728190730088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8115399265656003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00501858299750732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9721853813763446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2663260639545174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6109319872007004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5706537786312966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26742583364687583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.017728724769294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9876731523032027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4089351918216435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8109054889877669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8976519403623355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5663284383164047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4636699407076581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0014300506249959669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5685580142960989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03458994949087557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29742070335819315, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09769223289581519, enabled: true}
history:
  - [0, 5.844913290874931, 0.32653896718216385, 1.1499853305840086, 0, 61, 3, 6, 20, 0]
  - [1, 7.229942193916621, 1.230632645237685, 1.8875340303879364, 0, 131, 6, 6, 20, 0]
  - [2, 8.620061769186325, 0.9790775369685517, 1.8336635764587452, 0, 252, 3, 6, 20, 0]
  - [3, 8.620061769186325, 0.9510908232394023, 1.7089219856860498, 0, 300, 4, 6, 20, 0]
  - [4, 8.620061769186325, 1.3379797160646507, 2.003558398056545, 0, 474, 3, 6, 20, 0]
  - [5, 8.620061769186325, 1.0268624216358186, 1.910376649421371, 0, 520, 2, 6, 20, 0]
  - [6, 9.08958697224341, 1.1988826405823467, 2.0484221361772477, 0, 621, 3, 6, 20, 0]
  - [7, 9.966321252054813, 1.0597729739166295, 1.7890354244923306, 0, 717, 3, 6, 20, 0]
  - [8, 9.966321252054813, 1.1118998610529995, 2.197625920826797, 0, 800, 6, 6, 20, 0]
  - [9, 9.966321252054813, 1.1114697604422272, 1.9532102657503978, 0, 925, 6, 6, 20, 0]
  - [10, 9.966321252054813, 1.1895824163646656, 1.9658975761204207, 0, 1018, 5, 6, 20, 0]
  - [11, 9.966321252054813, 1.5501980896043137, 2.1780499451415656, 0, 1114, 7, 6, 20, 0]
  - [12, 9.966321252054813, 1.1679448353112196, 2.2863296434607414, 0, 1205, 9, 6, 20, 0]
  - [13, 10, 1.37249756423753, 2.4192850398849552, 0, 1345, 10, 6, 20, 0]
  - [14, 10, 1.752934196721234, 2.7569751656256476, 0, 1467, 8, 6, 20, 0]
  - [15, 10, 1.7467589526966376, 2.5393451703258556, 0, 1504, 7, 6, 20, 0]
  - [16, 10, 1.8339792134313069, 2.6904741462099433, 0, 1665, 8, 6, 20, 0]
  - [17, 10, 1.1317916292510428, 2.1428795252165083, 0, 1718, 9, 6, 20, 0]
  - [18, 10, 1.6583596001716752, 2.5090363446207777, 0, 1883, 6, 6, 20, 0]
  - [19, 10, 1.9521838954413828, 3.0680228887785703, 0, 1940, 9, 6, 20, 0]
  - [20, 10, 1.5550614099396736, 2.7614973261210998, 0, 2006, 9, 6, 20, 0]
  - [21, 10, 1.6425133612881735, 2.8384427749029615, 0, 2124, 7, 6, 20, 0]
  - [22, 10, 1.3393074194303525, 2.6695828795573284, 0, 2226, 6, 6, 20.01, 0.01]
  - [23, 10, 1.7581705242943653, 2.9291177107614255, 0, 2307, 5, 6, 20, 0]
  - [24, 10, 1.3783705808360602, 2.763045348652552, 0, 2422, 6, 6, 20, 0]
  - [25, 10, 1.289487010834417, 2.779092686142466, 0, 2506, 6, 6, 20, 0]
  - [26, 10, 1.530235257553643, 2.904904478799777, 0, 2618, 7, 6, 20.01, 0.01]
  - [27, 10, 1.1960009208030202, 2.508783250771124, 0, 2712, 5, 6, 20.04, 0.06]
  - [28, 10, 1.4705637456101561, 2.956996409379276, 0, 2822, 11, 6, 20.03, 0.05]
  - [29, 10, 1.3085141236696842, 2.6061595737591756, 0, 2915, 8, 6, 20.31, 0.31]
  - [30, 10, 1.3727895506485899, 2.3244854010359464, 0, 3018, 5, 6, 20.06, 0.06]
  - [31, 10, 1.267143682293733, 2.4472071449748514, 0, 3140, 5, 6, 20.31, 0.25]
  - [32, 10, 1.7278205597321536, 2.555767707022659, 0, 3230, 7, 6, 20.28, 0.2]
  - [33, 10, 1.6540463607946656, 2.6617780145482155, 0, 3325, 6, 6, 20.28, 0.15]
  - [34, 10, 1.4392217175156827, 2.4447709635690105, 0, 3420, 6, 6, 20.44, 0.22]
  - [35, 10, 1.4260330853564602, 2.8230126183166275, 0, 3500, 6, 6, 20.22, 0.11]
  - [36, 10, 1.296820070681401, 2.425415764288884, 0, 3600, 4, 6, 20.7, 0.35]
  - [37, 10, 1.2449887336900425, 2.150145570734117, 0, 3700, 5, 6, 20.68, 0.34]
  - [38, 10, 1.5439671507449366, 2.263181067284852, 0, 3800, 7, 6, 20.49, 0.25]
  - [39, 10, 1.8196741186139544, 2.5795011759783852, 0, 3900, 7, 6, 20.42, 0.21]
  - [40, 10, 1.6604726995312904, 2.405922196487496, 0, 4000, 9, 6, 20.5, 0.25]
  - [41, 10, 2.1477191320812876, 2.840940608914068, 0, 4100, 9, 6, 20.96, 0.48]
  - [42, 10, 1.929788975430643, 2.895203465678021, 0, 4200, 11, 6, 20.74, 0.37]
  - [43, 10, 2.126457573727228, 2.878263291755312, 0, 4300, 11, 6, 20.84, 0.42]
  - [44, 10, 2.062923968760494, 2.6093145970435754, 0, 4400, 10, 6, 20.64, 0.32]
  - [45, 10, 2.051292352677578, 2.8508010986592778, 0, 4500, 8, 6, 20.72, 0.36]
  - [46, 10, 1.9334602386621227, 3.018788095583021, 0, 4600, 11, 6, 20.68, 0.34]
  - [47, 10, 1.3931263703258348, 2.531190311795288, 0, 4721, 8, 6, 20.38, 0.19]
  - [48, 10, 1.8159584956059647, 2.88618674376928, 0, 4800, 8, 6, 20.56, 0.28]
  - [49, 10, 2.1556300208867145, 3.0656716114899205, 0, 4900, 9, 6, 20.74, 0.37]
  - [50, 10, 1.7069478120698631, 2.9551696937364054, 0, 5000, 6, 6, 21.38, 0.69]
  - [51, 10, 2.2690987550257278, 2.960198197613983, 0, 5100, 5, 6, 20.62, 0.31]
  - [52, 10, 1.74825389654149, 2.9950436147371176, 0, 5200, 6, 6, 21.22, 0.61]
  - [53, 10, 2.105381629696245, 3.2587886379168745, 0, 5300, 7, 6, 21.02, 0.51]
  - [54, 10, 1.811640687332436, 2.7444941641277456, 0, 5400, 8, 6, 20.76, 0.38]
  - [55, 10, 1.655858331567809, 2.9678995831039323, 0, 5500, 8, 6, 20.64, 0.32]
  - [56, 10, 1.6074576000049965, 2.4876284437316127, 0, 5600, 10, 6, 21.24, 0.62]
  - [57, 10, 1.8735498940268038, 2.606483142513036, 0, 5700, 10, 6, 21.18, 0.59]
  - [58, 10, 2.087198916158656, 2.8005111471873123, 0, 5812, 10, 6, 21.2, 0.6]
  - [59, 10, 2.024563188460639, 2.8090418463731446, 0, 5906, 10, 6, 21.36, 0.68]
  - [60, 10, 1.75090808319317, 2.7865598389606525, 0, 6000, 10, 6, 21.74, 0.87]
  - [61, 10, 1.5687316981168422, 2.8460413142287027, 0, 6100, 12, 6, 21.56, 0.78]
  - [62, 10, 2.000719494711798, 3.070820434506238, 0, 6200, 10, 6, 21.7, 0.85]
  - [63, 10, 3.074031453728901, 3.5922146449937316, 0, 6300, 12, 6, 21.5, 0.75]
  - [64, 10, 2.4795020614076844, 3.1032321665046507, 0, 6400, 15, 6, 21.59, 0.79]
  - [65, 10, 2.617865134356252, 3.150525151444701, 0, 6500, 14, 6, 21.5, 0.75]
  - [66, 10, 2.1646659346860764, 3.093077797525782, 0, 6600, 10, 6, 21.84, 0.92]
  - [67, 10, 3.126743036751664, 3.804837106579782, 0, 6700, 12, 6, 21.71, 0.85]
  - [68, 10, 2.203115857342853, 3.387948354389389, 0, 6800, 13, 6, 21.68, 0.84]
  - [69, 10, 2.6012177603341167, 3.492251101552103, 0, 6900, 13, 6, 21.82, 0.91]
  - [70, 10, 2.666260822202308, 3.5452925743255808, 0, 7000, 11, 6, 21.8, 0.9]
  - [71, 10, 2.929152875704629, 3.5901893015110002, 0, 7100, 12, 6, 21.88, 0.94]
  - [72, 10, 2.6102401378994102, 3.570331786458216, 0, 7200, 11, 6, 21.64, 0.82]
  - [73, 10, 1.9856434818825814, 3.291046594023198, 0, 7312, 11, 6, 21.8, 0.9]
  - [74, 10, 2.454162309960942, 3.3421364495443115, 0, 7400, 11, 6, 21.74, 0.87]
  - [75, 10, 2.8856008169357437, 3.526278124256399, 0, 7500, 16, 6, 21.8, 0.9]
  - [76, 10, 2.6204805083137384, 3.583482121298055, 0, 7600, 13, 6, 21.7, 0.85]
  - [77, 10, 2.244709229876222, 3.328119662119002, 0, 7700, 11, 6, 21.71, 0.85]
  - [78, 10, 2.5803387787953365, 3.5550137207380965, 0, 7800, 11, 6, 21.87, 0.94]
  - [79, 10, 2.772371805620962, 3.9176486279426195, 0, 7900, 15, 6, 21.54, 0.77]
  - [80, 10, 1.86990746014405, 3.32173485953528, 0, 8000, 14, 6, 21.86, 0.93]
  - [81, 10, 2.1365125181331384, 3.2784237343044027, 0, 8100, 10, 6, 21.86, 0.93]
  - [82, 10, 2.7292490602159085, 3.6744346982712295, 0, 8200, 12, 6, 21.74, 0.87]
  - [83, 10, 2.7232344747844675, 3.584519129155691, 0, 8300, 11, 6, 21.69, 0.84]
  - [84, 10, 2.2376374066011078, 3.342294069683101, 0, 8400, 13, 6, 21.7, 0.85]
  - [85, 10, 2.799022933414241, 3.6768290446834593, 0, 8500, 9, 6, 21.64, 0.82]
  - [86, 10, 2.1568325721255137, 3.49694637093456, 0, 8600, 8, 6, 21.78, 0.89]
  - [87, 10, 2.3126951345937834, 3.4773523346737742, 0, 8700, 10, 6, 21.84, 0.92]
  - [88, 10, 2.0878486198407926, 3.1385119236963592, 0, 8800, 9, 6, 21.76, 0.88]
  - [89, 10, 2.5314687502924884, 3.471767877516086, 0, 8900, 8, 6, 21.82, 0.91]
  - [90, 10, 2.5313521010305804, 3.450391693683782, 0, 9000, 11, 6, 21.54, 0.77]
  - [91, 10, 2.0923257611060087, 3.0453705054042377, 0, 9100, 12, 6, 21.86, 0.93]
  - [92, 10, 2.2361580148966573, 3.2424453080524613, 0, 9200, 12, 6, 21.8, 0.9]
  - [93, 10, 2.3325607671197575, 3.181345727606106, 0, 9343, 11, 6, 21.6, 0.8]
  - [94, 10, 2.2579046093348776, 3.464879976780269, 0, 9406, 10, 6, 22, 1]
  - [95, 10, 2.33359212112043, 3.446786318268027, 0, 9508, 10, 6, 22, 1]
  - [96, 10, 2.3704007461349095, 3.2422979784222354, 0, 9613, 11, 6, 22, 1]
  - [97, 10, 2.1161356259105255, 3.043374017439671, 0, 9716, 8, 6, 22, 1]
  - [98, 10, 1.8035734608387441, 2.969032089943949, 0, 9816, 11, 6, 22, 1]
  - [99, 10, 2.1466305913374084, 3.2050701382002087, 0, 9900, 6, 6, 22.01, 1]
# checksum fnv1a64 129aa11d2f7f8cba
