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

rng: 5395277935460824614 12197856488634558978 2954367187015769240 14500328324074795525 2825218404175428319 9735544662523857022 6288736052401467312 11367564480343760485 17498267836662434567 10651340288087089147 5601905244656331420 8606291668880721318 7385442587434840013 3103975052632789211 1062567657348700962 11812400896441868620 2937178230722376006 9984561827290459702 9829834851221120784 5064728005163320394 3620266446639375178 17473463780265690805 7192251119791110146 799320480986391258 11434484039891795583 6515565199378983487 5733988479724779486 9040210061978424411 41128999794221146 4096637193547065257 4509664172873443090 4917999033847749936 4029532497973193273 10160240911416362627 16459230134678940950 15326299761376517465 4948285478715952546 6494707446122354741 4475921998705882682 8507079023357562246 3836523599049195094 12106103536403689712 14169014923545587138 9968669962925983884 6714572000376343862 13394387371696069463 17327662602217463564 18330867321387396055 4350356546886448890 11151079184342554340 16804612537335255274 2620620690225522117 11817148143550390283 14031988393134278891 8756237409145525024 3455957145034462551 4393288859940143301 10387311324290915668 3224947312983067056 586269363413931887 13282075675130910747 2037729514171385069 7925137731373532672 16348577914654132550 11548643072152019944 4075925548186127429 3501224346009533733 13309805082631873136 287170835357514735 17829046143944849944 9298742492519257135 10492987195514798579 1823989528836655324 15483700903588649579 5088056057094891918 15667537447970484479 11989760861310919470 14001247147636344029 57796934394612722 14538739907508867436 4208664776577751411 12549348617203389202 5169892235134950617 11225184352029379745 16314722118373422614 5068575725229217000 11871741834505118046 3153759014314045940 8403541437529577053 7951294062754546257 13614300908899324777 677237021032130872 8093302149115452733 8857289108467815352 1413078031711912029 12600878329675808125 9549207972735586089 18428940104450403272 1692449880425781183 680039223288201082 4579759297955530788 2359717788543293231 17494008205910035231 16146283437961123548 15093660562687698269 1259281882722919788 4357828563532238470 6908261697279707476 5629589945257800579 3336520609049573843 18262723884195493720 15520974551735303491 14062437146102848937 1843811563426823899 11714254542551173211 16772891789956747118 1349656084439538484 2943851577372202832 6746109593232218760 6009091549432843599 10465586271473392238 17589640197280814119 17454831183076588749 948186366435753764 10759727214925014187 13643456333939616189 16259551581882296298 9417190766984263484 15328210553789222418 12483413717774305886 15477243048098258776 8438254306305436356 8076097561016771362 8411148419906755365 15737958815904317634 3800751027810617854 13458253061049696594 13737361034979489511 518592450337678936 7044242009714349682 3806971080041248546 405753636363448827 1057170723275058759 2873569664224317377 8959127492714758501 1179252251955960010 2379289729845289611 7892149339343134363 9921252822072800204 13223470722564187787 387456716721498331 6721966724577311385 12524017875215823473 3572422996537416081 12577546746688758937 17896246772021936615 4512867646240842210 7198346897032363756 15459954061323935713 11427465854921950410 3662633895747528546 17637359436747898222 18190255825667639100 5543775835161935119 10488544028381323843 575526288330900410 15343024171561979275 2253675701558551746 9352300482768867081 3802182412909286287 16190041825622573713 15516523248601940672 4265144874775876220 3053652752454933292 7537734412535522616 14915973686655175600 1778613269834448366 16700532265958917859 576036254873685285 13953647836396068165 4670958889329845469 5285701707925586440 3970186463621265933 14259821768617427721 16526911436015806427 5158028997738714242 5837909921599735404 2634015037521317969 18226259508822037763 8692112141002714533 10481043301492182468 2557295191162831862 1677072356270387909 1205043920137040563 17238162706466579913 11497530224333724211 155588361686676150 12657739491192012615 6757360475287015934 9072983340641265972 11324600346017731183 7074504818656938913 4228450096425115517 10313223680289127451 10334408957950980916 18401056202179087095 9508184652212060899 8145302049125849947 488447701027320866 7495798100733324678 18139203629341469410 14365709927459333049 10855093855743847560 7221666200605252330 8764215447486978686 14647420268376828565 4996301567473625713 5238068753920343654 13019190998954000980 16089432158883043925 6795498960431967432 9071751475748484538 7220921346541101093 12752783948259845768 12832049302614131142 15559794410373132875 10986215373698757709 5778537222406325563 2501636101221316039 14529886075927372241 9378068432076921314 7011350707402408520 1204789577986415672 900503557486733585 12169184028091505511 3244843612599068837 8873401090029499958 3802031509173095243 12434870970993241824 9775341621607001223 3290095655366717804 5535951238992259601 7453613070974248686 7777280531935897884 11724865346859677367 5624928078248029216 8072664446575164627 2462668144305344902 14335468278859680670 4820556537661700300 6239637745471635218 3555412662881383678 14205255323507052291 12683786119545719908 817459833661041920 3091395520826397807 17744069482774266324 16649383699438242150 8715854111788018521 8280593869789281967 16730951143578034392 9361483844834801131 4848519858795150637 10317722701439635160 5445986788207005611 14684916606643947772 10594981597813997773 743473028491679604 14929668859091840810 11654375115999659973 176412098408720743 17376936213362909741 17737444617348880185 9342824260837182142 10242351472962490658 11660972327268128922 10572870446649747142 12286025907002082301 4042526847764860654 8914946153972164699 6841252721721870630 3209699338121314 6537392162451437719 3196122070901404896 13086996395032066833 3142200629588590231 8291059722897370134 717874627206534563 1780359690599405746 3961177462994889082 6039747713867107294 2764460220792305975 4762561583642259228 596838361173237457 11354358856391361671 893396780305040840 3896597174972133932 7436268007293270600 178523486927170351 6243463460599044734 16822277453368423456 1501891334982711249 9955156149929353359 1115134299021897751 2748485958907286414 8182886535926885291 3656160187975482703 15714126476476931135 11455899842516648609 14257029971314317627 15313834090524868493 10166791060870388468 112
next_genome_id: 10000
next_species_id: 224
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 6, 27]]
  splits: [[1, 6, 9], [1, 7, 10], [2, 6, 12], [3, 8, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4404926502630455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.02242328763686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.114259270022684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8798883645108391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7134039422636116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1595906236524067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9574711255631212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.048131326966014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4748001971263405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0374727241911843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18954873700068203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0038179376145022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3511735408353562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07730073712884011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.357825001715787, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7405728377024303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6817165252582045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4839332792811926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5472984939381368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.623157874916135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.312925934749437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4803578411033276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.796910263526097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3478963308815572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3489988599631153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8032325759729266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3025759222870488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.251817288146494, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8295142382702532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3390124552215519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49833248409938946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.315715801106983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7118244372510403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.13881681420576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0709008624878544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4101358448245733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3086558767960157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2677825340856879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2427895794566206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39241197182288834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2304860574191119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6364484606240632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.503790725976735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3075213804756014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8493795331853977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2447576811906622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8059383413199395, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3489988599631153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5490368063925568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19565361231111467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7893632533588253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3399318860206357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.440530823072466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0720931066363524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8658638656756692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1741370879324462, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6974752228808537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.315715801106983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3959439696681054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2276780235443598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14034375063959484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7091093690289756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3086558767960157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9780658975433898, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32997322668752704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6310573269157267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525622522508812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4507260362269845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9250962923935393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13213103258175724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3614883820190586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3718381490126137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8414434360325063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7330306942357889, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.014082792860019885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1218331200772091, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6539764522001817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1902017093550947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.175757278178827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7405728377024303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5595353440949906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7483786014614355, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7384583030693959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14808103455600075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4195086187806366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8885555267131964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8547020164533381, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1749198071699283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.116727314299428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5321312311632305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6379477808928893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8510562590090139, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0865000154692589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.563400168820131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15840783318675222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43152311263983356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.315715801106983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2880102258233657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.838715753261428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6239267117720746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.319290306900494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7411149588368862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8362995861960074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1544591936585866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7084567528527246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5110485027094147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9795049429232039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4655469390722632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3401743059946818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1520640538590092, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4676892225278113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.550042398138761, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5715664121450417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4777627012096985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105899030869878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11272476091828809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14980144960052422, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5595353440949906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.678046381879465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.631335306870996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07184782179079818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.518455970808037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3987867384174297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0418838336853877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17393126041924722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9608133880396457, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1250315527213615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0880831056821267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9663082973843886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9371934077221948, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08404261007163849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16117605904784443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37540053187745015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2497522545347728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3570429020133754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6475979090524745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2337080012609671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1549559139815022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7305937644203302, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.123613339801262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7465606696898069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.945073675413343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.058547646625322136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.477151214305024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.385037691809345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2899062290995258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5880183592540233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1168721694863546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5730766066140002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2639725137623277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3974762569408579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7841746178446596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9574711255631212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5051008232609155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412197182698962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4046752703564707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08974675617930782, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06584246967122276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7690659914205447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6318658074434693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3033168241164033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412197182698962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.359338499222803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3661356835541938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9467041932976261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5874161710380569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1606285802051612, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9171103379276737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08204077823574663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9592565958885761, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4777627012096985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9105899030869878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7978776800615285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9984915774668195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0880831056821267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0887768353719578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3555144685156091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8894295498598808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13293091740430996, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0880831056821267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.147541329722312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6111823217254356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8639518530092067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1085905957099964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.321676116531175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9629730755954504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2328948582824388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2427895794566206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5458200110236677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24994202555577505, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8742715646286321, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3661356835541938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.13881681420576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5382585441839498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4017688791291696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08204077823574663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4777627012096985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1792639182550335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.572534949820217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2608515231695057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715727590333969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30193548915205587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8753694796042173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3994855553737584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4255621033626835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4721493073211914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2427895794566206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4822896561411645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6792826620160054, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6286182402474219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5949864139073633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8648528323435704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8057877970814769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3704733107673703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4657193009079412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7621516266382117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7971585232709493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9912819121980386, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525622522508812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14757594917424322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2698171851898732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30661245493532496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20241191062018238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3974762569408579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.70368197354437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5874468617534494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9574711255631212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8175308555936488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5729043181096753, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3489988599631153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.915405269875071, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715727590333969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7523313756042499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5226456803841238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6236373742460144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.308098325710396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7288317768381973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9632832853706246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10856008979673692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1801275510508553, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9230575307013903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.111383408859204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6065705967479262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412197182698962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4308803277432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7962403272619222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9000477167220212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02619704419458302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26062215172685244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6177987835537837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6490447900078669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8597904688134679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.793787808483713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13412688931113514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1313181928917348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7397575877531972, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525622522508812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.142583439744384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5975784164337745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5639242741630293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5659521413193424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.067930834422356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26062215172685244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.178551515719532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2646075388023283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7399383333097576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1313181928917348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8282305382252261, enabled: true}
  - id: 9933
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9768853885951787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9250962923935393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2963412497432358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.623157874916135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8325505974002048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4117691932679755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0424609591748735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3489988599631153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7198292280108347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5975784164337745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5266256315472541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8798883645108391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26062215172685244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1881792225791186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6490447900078669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.129897679799237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.41390624275104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09925857469458746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7498629922886173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2971076908724952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1848504573280587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11382086402178243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8648528323435704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0422208311188352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26062215172685244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6490447900078669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8369846910798056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5110485027094147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6384623808417011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3661356835541938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20241191062018238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2386456910139918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4676892225278113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.719950092823204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6425000937522696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11272476091828809, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.085821547725826, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7682645924186222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100399541188707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3148216649583047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05279005732605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7893087794053435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.11832343925126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5990639696393376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.924480422295064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39184799979186824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.922814086808319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412197182698962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2961468616769165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0087174128682515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5780092739323022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24821374567211799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2276780235443598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4223188937687821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7840231926096172, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3325916014697965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8597904688134679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7690659914205447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1761124692935723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1813352888240154, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.631335306870996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6166490619028292, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20241191062018238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1537308178814145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.083572045807344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8842927582294173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6415127802629947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.41390624275104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6788814687156678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.060295497665359, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1922614615889566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7786396404866575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0038179376145022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.642794625625801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2199398132115384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2328948582824388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7405728377024303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8444675864966933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7871169249871843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.412197182698962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2839894029875554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1314716302563856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24821374567211799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2276780235443598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02619704419458302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.968328817235179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9171103379276737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8597904688134679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3111771919240858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2582872951477537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8216756154500873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.315715801106983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8885555267131964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.088551984673476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.512487152224315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1256909330356506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7411149588368862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5975628608763608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.629116831804429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7198292280108347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4162924349231136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7954119033914295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1583755766734556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26062215172685244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9696685387877273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4998265834203064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9701592102482541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.968490889318113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3658711667889722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1313181928917348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0856026859699264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715773201045214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6558406364401795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5808338016420782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.525622522508812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4751953929967263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1848504573280587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22137587831272396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3453361172780207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8648528323435704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0773935290876873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9386527294620395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5134173403357514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7414084657905677, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.189829419230394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.827142003549511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14521773312346187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16311009438878465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2497522545347728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3064620098243374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2646075388023283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.119779272315404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1549559139815022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4916733462360656, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03858923918284845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.315715801106983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8885555267131964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.13881681420576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.508055917747282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3478568093744963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2320250132914445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.035355174966285756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.567614037906888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6006759813007132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7721392322479492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308844929208352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0778568785974621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1663912374506897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8798883645108391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.50315827293698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.54105985298372, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1597408667268216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.67965180258545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29254093049466917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9171103379276737, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.137705354464912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08008051301504415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7323847588029886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29997826166700137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5758088053353534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.956077766296776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2276780235443598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8798883645108391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3993081992292655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3795206467997727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5427357825892398, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5579915689850425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8474381080451256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7981212278027776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7751003810108998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0618483989740668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5877984702483037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.402854775749187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7273613607598256, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22088637278472545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6350590740718017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14002274221014716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1069080826603135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2055225165375143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.22592111630324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6172474031131567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33089758767290234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.141536756788417, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.013009295063647563, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.004545279987011, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.027252676843227852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7723214573152435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8639505527696686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05504245345367481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523919818437447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.053762139778037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.5581083014349515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8335789902289095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9065143782901982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924921359881863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40313169462516685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.778097495485632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01823795121960442, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360602209058575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27316966118673447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9257087631833902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0914627914216073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9142419367825279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.914671728129659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34523650387806604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1693051029888561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4769899942740841, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3071056826157325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3425645373731465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6682451007188375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.336585797798291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5339655156255851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9751744458254517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4045099065301332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40835983510002194, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2043416010637453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9614782950415999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.334497707665305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.913135052784247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11999673265682942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.570189958232906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1275097690119487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9571986001150053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.664348446572898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15471476895202393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44349741623229794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.210318234725002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8983556049122512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0075621838413316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9643210355942871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523919818437447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24819545450208658, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2291557259141659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8092847074676333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.2292920785891175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03274462963710301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26033197533305175, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.523006226308371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1892753273787253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21844822439279032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26577555196725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.783444639991895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5921089254070495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47740226716655343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4188747739294953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5082222794414504, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37039178280624674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7113600279690988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9277939089198535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4937175795165603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10081187376019657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0963490685164955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.570921292700625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1604873283099022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9477008354210462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7171047037612056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9380528652806159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2456320331894311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46792640437751265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4181227606361813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11575393560493863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.27386308681347, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4870676690926863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5487270172235084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2082046867734455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6704708907217254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.33651756306185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145461290158842, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5941318972989311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6598999915886095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2431950946584427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523919818437447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5320562730011904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9897464358641606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3867835035736649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23021928047062448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7570953463158239, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5280517384673955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1599618785667616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6219793227332044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1099742090292506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8799706682175421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2500643665823787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7047000986455236, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7277574569277088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46965543874477417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.924334503219973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04802609087204478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0942558444261556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6808360102484596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.93299640222016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.525285183728158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3784711751484346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.537252910777571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9759562324277955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.115536487342993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41273683898423497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4555694793463414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.521023035277654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4670833018652316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1276119535823845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6984737113385535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7044113437684447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1530798753580358, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8877286244699122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0829579271423466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48839187730754985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14770856857091474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5439344150337657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7994575688203822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.722976199491036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5655207543899534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11280542442215163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.523919818437447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43894269782623513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5130336394781163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.970464230162185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3190363832972745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525521356044076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9045792517171953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9350832492562273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.888106034044579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.485006716914524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6702722266740773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4654222889745547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2402650840776704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0880808139499627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5341172350246834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10694814429062882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.624849897911997, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0568008804920423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08465024761405426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7334426402179979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.863920277788574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.090808481394687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34210517152722375, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4320772312448062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5603993757875493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5069114327876663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1710044815507792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9234131879856864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3111172530272972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.285821742832565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3801104705232471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.026449950552319856, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22405046143933904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5177883427959997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.06692989998529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46399606826145906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09499234696386216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15121871135572995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5782053081697236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7779565872092965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22583820425496326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9245807639408645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6349075983427146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8829834505787628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33665587313037904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2642100021545284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8705504078254311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.03342346045630684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.421510214775721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17324866703873118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217314684528918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.35847977499889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2087443314364943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7881017464058218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7294829965577896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6800654404031848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0673959934490405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8315033573151809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0788502133165156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.284641924382888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7150681895732477, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7673652548249275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8336303748009164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14475163277633463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.959601375851775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17210504317438385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38345686391769734, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4411983908435142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.591259843524944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.582779356231934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5909311383793616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6509275611900516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.828827483350987, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5208933145223844, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5568000742421446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2693410894849437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.371395986550054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7502818754389735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10387231915213192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43884150078975875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7420892033808746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.16474836614013638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.893007885381377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7283411501219721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5240608075921342, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6395749547462769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2216882495208234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3289817668907504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5497616133113783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1621886237960506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0536383832743987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8045009818442828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5758939997946344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5954057008782616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04587463461445296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7306283641031204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7002294146608903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.703337156836886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.994004351680299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21877505055410507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1458653789190176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0903829913948062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2919036247356954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.333271423209086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5386496404195296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4636302860253196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6290970096493582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2222260870710258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4269051510158097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.157748377949686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5706425399846653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6956945154019014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8304101031034927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0111471953704623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.972931223452274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.008910643685153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0037803109067319762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28840617603835433, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.681026740150185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9735592579410052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9143704695847845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03212504556058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.37619634929202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4245816859869388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2601662053460126, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0004900385896403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8167019937497513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398977274412478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.943364164727956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.754554404658961, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08093048964055277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3737672684861373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3844278419582595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7181843045890137, enabled: true}
species:
  - id: 10
    best_fitness: 6.990842868317486
    last_improved: 75
    created: 7
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9918, 9919, 9921, 9922, 9923, 9924, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9966]
    representative:
      id: 9865
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5975628608763608, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5407837791969479, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.172807849111568, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.03148961690898817, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9468067596147277, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.6290463327227083, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.4676892225278113, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4998265834203064, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3952031456669762, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 192
    best_fitness: 1.1259790084618004
    last_improved: 91
    created: 85
    members: [9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0193112285011239, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3390801776243454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7003870436761193, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1501794296008481, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.019298416570342, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5889924259090982, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.999793770288015, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6243988415965668, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3451931250592062, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.26772012767992287, enabled: true}
  - id: 219
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9917]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3245126363980582, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4338587875641462, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7818195033541461, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.45288205166968715, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3526566432517233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8648528323435704, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.374359563539503, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.081008973892227, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4777088740992297, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7059452446464465, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.508919972457232, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.7405728377024303, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.472436779286893, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.529126074518053, enabled: true}
  - id: 222
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9920]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5880183592540233, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1168721694863546, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5730766066140002, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2639725137623277, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3974762569408579, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.7841746178446596, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9574711255631212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 223
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9925]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8742715646286321, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3661356835541938, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.13881681420576, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5382585441839498, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4017688791291696, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.08204077823574663, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4777627012096985, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1792639182550335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
champion:
  fitness: 6.990842868317486
  generation: 75
  genome:
    id: 7552
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
history:
  - [0, 9.427152922864957e-40, 9.427152922864957e-42, 9.379898725933586e-41, 0, 59, 3, 6, 20, 0]
  - [1, 4.898069964531885e-19, 4.898069964531925e-21, 4.8735180807784915e-20, 0, 142, 4, 6, 20, 0]
  - [2, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 200, 4, 6, 20, 0]
  - [3, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 300, 5, 6, 20, 0]
  - [4, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 400, 7, 6, 20, 0]
  - [5, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 500, 7, 6, 20, 0]
  - [6, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 600, 8, 6, 20, 0]
  - [7, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 700, 10, 6, 20, 0]
  - [8, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 800, 9, 6, 20, 0]
  - [9, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 900, 11, 6, 20, 0]
  - [10, 4.898069964531885e-19, 6.4113508140098764e-21, 5.086261310062949e-20, 0, 1000, 8, 6, 20, 0]
  - [11, 4.898069964531885e-19, 6.411350826857846e-21, 5.086261309900998e-20, 0, 1126, 7, 6, 20.01, 0.01]
  - [12, 4.898069964531885e-19, 4.898069977379855e-21, 4.8735180806493754e-20, 0, 1214, 6, 6, 20, 0]
  - [13, 1.5909869822772937e-13, 1.5909919037104224e-15, 1.583012010511315e-14, 0, 1361, 6, 6, 20, 0]
  - [14, 0.8845884051281714, 0.008845884051283304, 0.08801543501127103, 0, 1441, 7, 6, 20, 0]
  - [15, 0.8845884051281714, 0.008845884098096042, 0.08801543500656633, 0, 1500, 1, 6, 20, 0]
  - [16, 0.8845884051281714, 0.008846313786942967, 0.08801539192505305, 0, 1600, 4, 6, 20.01, 0.01]
  - [17, 0.9363625814684646, 0.01820950986596636, 0.1275191321137977, 0, 1734, 6, 6, 20, 0]
  - [18, 0.9363625814684646, 0.009785328570324757, 0.09321898675702527, 0, 1800, 5, 6, 20, 0]
  - [19, 0.9363625814684646, 0.020061275490743723, 0.1315712919729888, 0, 1900, 9, 6, 20, 0]
  - [20, 0.9363625814684646, 0.009363628383934001, 0.09316690025556729, 0, 2000, 5, 6, 20, 0]
  - [21, 0.9363625814684646, 0.00936362581468773, 0.09316690051378407, 0, 2100, 10, 6, 20, 0]
  - [22, 1.448141428686405, 0.023845066458793394, 0.17079314277852936, 0, 2290, 7, 6, 20, 0]
  - [23, 1.448141428686405, 0.02613639545879829, 0.17185472340508867, 0, 2335, 8, 6, 20, 0]
  - [24, 1.448141428686405, 0.029851381983317674, 0.19911387984236162, 0, 2400, 8, 6, 20, 0]
  - [25, 2.0838488315335884, 0.035319902602492875, 0.2512924590626791, 0, 2573, 7, 6, 20, 0]
  - [26, 2.0838488315335884, 0.0208427541530257, 0.20733991643167154, 0, 2600, 5, 6, 20, 0]
  - [27, 2.0838488315335884, 0.0211608317171871, 0.2073327500348215, 0, 2700, 6, 6, 20, 0]
  - [28, 2.0838488315335884, 0.02119393662412466, 0.20733477716369098, 0, 2800, 8, 6, 20, 0]
  - [29, 2.0838488315335884, 0.020838502814311318, 0.20734033936336788, 0, 2900, 3, 6, 20, 0]
  - [30, 2.0838488315335884, 0.020845832290653857, 0.20733961552175814, 0, 3000, 10, 6, 20, 0]
  - [31, 2.0838488315335884, 0.02096015926120232, 0.20733001506319448, 0, 3100, 10, 6, 20, 0]
  - [32, 2.0838488315335884, 0.02321161930635414, 0.2083247172503692, 0, 3200, 9, 6, 20, 0]
  - [33, 2.0838488315335884, 0.022529915121636025, 0.2078527239011729, 0, 3300, 8, 6, 20, 0]
  - [34, 2.0838488315335884, 0.020838509721133137, 0.20734033866926743, 0, 3400, 1, 6, 20, 0]
  - [35, 2.0838488315335884, 0.03015238630461371, 0.22625198938888008, 0, 3500, 5, 6, 20, 0]
  - [36, 2.0838488315335884, 0.0379132366193903, 0.23804323533375116, 0, 3600, 8, 6, 20, 0]
  - [37, 2.0838488315335884, 0.020838488681346686, 0.20734034078373856, 0, 3700, 3, 6, 20, 0]
  - [38, 2.0838488315335884, 0.020838488315352784, 0.20734034082052216, 0, 3800, 5, 6, 20, 0]
  - [39, 2.0838488315335884, 0.021080075525013803, 0.20732940385280194, 0, 3900, 9, 6, 20, 0]
  - [40, 2.0838488315335884, 0.044236920697220475, 0.2517668138587462, 0, 4000, 12, 6, 20, 0]
  - [41, 2.0838488315335884, 0.0351666625184831, 0.23891318781936086, 0, 4100, 7, 6, 20, 0]
  - [42, 2.0838488315335884, 0.034259454523593365, 0.245484690332357, 0, 4200, 10, 6, 20, 0]
  - [43, 2.0838488315335884, 0.03451687123955709, 0.24545371521560866, 0, 4300, 6, 6, 20, 0]
  - [44, 2.0838488315335884, 0.036816203423071237, 0.23727859607316493, 0, 4400, 6, 6, 20, 0]
  - [45, 2.0838488315335884, 0.0365291318403013, 0.23660280684405127, 0, 4500, 7, 6, 20, 0]
  - [46, 2.1628745660640947, 0.04489474199692184, 0.2979455769139816, 0, 4681, 8, 6, 20, 0]
  - [47, 2.190549175969047, 0.0592826667074246, 0.32843722215272697, 0, 4788, 6, 6, 20, 0]
  - [48, 2.190549175969047, 0.037029791300974384, 0.2508180011017546, 0, 4800, 7, 6, 20, 0]
  - [49, 2.190549175969047, 0.022021618578167628, 0.21794665023562798, 0, 4900, 5, 6, 20, 0]
  - [50, 2.190549175969047, 0.03260429739786812, 0.24159262539666365, 0, 5000, 6, 6, 20, 0]
  - [51, 6.2876217934999055, 0.08509966881918278, 0.6603731381038238, 0, 5181, 3, 6, 20, 0]
  - [52, 6.2876217934999055, 0.06287621793500016, 0.6256104693810218, 0, 5200, 8, 6, 20, 0]
  - [53, 6.2876217934999055, 0.06288135610472664, 0.6256099550642212, 0, 5300, 5, 6, 20, 0]
  - [54, 6.2876217934999055, 0.07852286144837492, 0.6335322888930031, 0, 5400, 1, 6, 20, 0]
  - [55, 6.2876217934999055, 0.06884034614126958, 0.627594138700214, 0, 5500, 2, 6, 20, 0]
  - [56, 6.2876217934999055, 0.06297943672383266, 0.6256009335044268, 0, 5600, 1, 6, 20, 0]
  - [57, 6.2876217934999055, 0.06333553478638827, 0.6255809979946706, 0, 5700, 2, 6, 20, 0]
  - [58, 6.2876217934999055, 0.06287621793499948, 0.6256104693810219, 0, 5800, 8, 6, 20, 0]
  - [59, 6.2876217934999055, 0.0628762392445795, 0.6256104672393602, 0, 5900, 3, 6, 20, 0]
  - [60, 6.2876217934999055, 0.06287621798695224, 0.6256104693757978, 0, 6000, 4, 6, 20, 0]
  - [61, 6.2876217934999055, 0.07698518084401021, 0.6318110209344535, 0, 6100, 5, 6, 20, 0]
  - [62, 6.2876217934999055, 0.06288010896638468, 0.6256100795154583, 0, 6200, 4, 6, 20, 0]
  - [63, 6.2876217934999055, 0.06287839514865878, 0.6256102509378044, 0, 6300, 10, 6, 20, 0]
  - [64, 6.2876217934999055, 0.07391680358026957, 0.6340880327285843, 0, 6400, 3, 6, 20, 0]
  - [65, 6.2876217934999055, 0.06287621881026223, 0.625610469293052, 0, 6500, 5, 6, 20, 0]
  - [66, 6.2876217934999055, 0.06288251664253441, 0.6256098394293438, 0, 6600, 12, 6, 20, 0]
  - [67, 6.2876217934999055, 0.06287792532566934, 0.625610298012435, 0, 6700, 5, 6, 20, 0]
  - [68, 6.2876217934999055, 0.0632400058712133, 0.6255812497768276, 0, 6800, 6, 6, 20, 0]
  - [69, 6.2876217934999055, 0.06317437223063802, 0.6255875370029892, 0, 6900, 4, 6, 20, 0]
  - [70, 6.2876217934999055, 0.06294184223921905, 0.6256042146047283, 0, 7000, 7, 6, 20, 0]
  - [71, 6.2876217934999055, 0.0628762486399128, 0.6256104662951355, 0, 7100, 6, 6, 20, 0]
  - [72, 6.2876217934999055, 0.06287621793499905, 0.6256104693810219, 0, 7200, 5, 6, 20, 0]
  - [73, 6.2876217934999055, 0.06288247008563161, 0.6256098441087823, 0, 7300, 1, 6, 20, 0]
  - [74, 6.2876217934999055, 0.06287624587583872, 0.6256104665729215, 0, 7400, 3, 6, 20, 0]
  - [75, 6.990842868317486, 0.13278464663541237, 0.9308216563305308, 0, 7552, 7, 6, 20, 0]
  - [76, 6.990842868317486, 0.10114572944204153, 0.7281798676078665, 0, 7600, 2, 6, 20, 0]
  - [77, 6.990842868317486, 0.08060699108470866, 0.7026139288377519, 0, 7700, 6, 6, 20, 0]
  - [78, 6.990842868317486, 0.07022065177726759, 0.695555640107302, 0, 7800, 6, 6, 20, 0]
  - [79, 6.990842868317486, 0.06990860344311989, 0.6955800653143691, 0, 7900, 9, 6, 20, 0]
  - [80, 6.990842868317486, 0.06991120852124753, 0.695579803934579, 0, 8000, 10, 6, 20, 0]
  - [81, 6.990842868317486, 0.06990954336042654, 0.6955799708811012, 0, 8100, 5, 6, 20, 0]
  - [82, 6.990842868317486, 0.06991882343065182, 0.6955790424908397, 0, 8200, 8, 6, 20, 0]
  - [83, 6.990842868317486, 0.08098892162582577, 0.7030997388649746, 0, 8300, 5, 6, 20.01, 0.01]
  - [84, 6.990842868317486, 0.10214601129788345, 0.7611966869085028, 0, 8400, 5, 6, 20, 0]
  - [85, 6.990842868317486, 0.16830412575122908, 0.984579918507688, 0, 8500, 4, 6, 20.01, 0.01]
  - [86, 6.990842868317486, 0.09590020032774804, 0.7120820034294038, 0, 8600, 6, 6, 20.01, 0.01]
  - [87, 6.990842868317486, 0.07522593563561236, 0.6970275229814874, 0, 8700, 7, 6, 20, 0]
  - [88, 6.990842868317486, 0.0761416430179121, 0.6974153734227281, 0, 8800, 2, 6, 20, 0]
  - [89, 6.990842868317486, 0.07241662398404074, 0.695688030669946, 0, 8900, 7, 6, 20, 0]
  - [90, 6.990842868317486, 0.08110972591541216, 0.7025736470602577, 0, 9000, 9, 6, 20, 0]
  - [91, 6.990842868317486, 0.1057408969593758, 0.7168768377158049, 0, 9100, 10, 6, 20, 0]
  - [92, 6.990842868317486, 0.09186825916550405, 0.7102128768448097, 0, 9200, 7, 6, 20, 0]
  - [93, 6.990842868317486, 0.08438057191956382, 0.7035898220440239, 0, 9300, 6, 6, 20, 0]
  - [94, 6.990842868317486, 0.09251011013275061, 0.7074101902534033, 0, 9400, 5, 6, 20, 0]
  - [95, 6.990842868317486, 0.08116821882473504, 0.7034265047770364, 0, 9500, 6, 6, 20, 0]
  - [96, 6.990842868317486, 0.08350225933934906, 0.7035272538907281, 0, 9600, 4, 6, 20, 0]
  - [97, 6.990842868317486, 0.0930149916856207, 0.7109409672529077, 0, 9700, 2, 6, 20, 0]
  - [98, 6.990842868317486, 0.08117620853017772, 0.7034255871061038, 0, 9800, 5, 6, 20, 0]
# checksum fnv1a64 d31fbb22e5e6f880
