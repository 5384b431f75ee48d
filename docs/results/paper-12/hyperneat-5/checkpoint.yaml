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

rng: 16770227156323752064 7310518395357186605 646396727301573215 15289252823724432849 715883487396244189 16918117232022415219 957574755116836909 16530302863622407618 11426757316194567435 2673408529959888550 15017735543524189845 7546537408797967822 13653893207222489412 14879239267010760383 3264625815884753697 15234733182542774143 5695451740428271797 12882748815208941087 8045203510802130708 2603232446593616616 5173979023491563458 493324970097572046 6363937520023608204 11207187665101606248 12455957985718976984 12979678839118498417 3514018067197300877 7482637517894237789 5141968695020630359 3571692343543498681 8871694282839638276 2486837369965173910 9983085588263895035 5340398772449669080 15925707949596075201 7643953994281180547 4183325553807298666 10253249566490134330 12045591517029954411 15629460211401264472 12048333617331219461 3248432190005491863 541974922423866147 5517935905527994137 2302942347131107798 8033528120185189937 14646115708419925603 11060409384132079052 7520481911084790722 13003855112304499441 6903708618100126990 15442259025914309608 8249611018594004181 6521615191201377194 5055882149599344258 6330324334964644556 933478382120391085 8104311893119171809 11985248901307669812 16479378194066162251 5898428009863980538 12717838543904140211 10052284281102893630 17883078329027469339 7345306203146993843 10222970055798126719 11522813448884541327 9469236209900392429 965559607904489319 5750526975977272918 9815314769435986438 4705327859635363906 4528536281781079438 15374631512038846783 2575811199585939746 15240235368559972970 9482423060866910867 3459242838877658768 11717873388934483253 16874314185301139855 15273458220375099190 6042622430502120956 12869052746104588162 12351953025998713405 15780679435672326007 14924746948856038774 11712146638754030663 17239693000929366748 8116469819164554914 11502851643483992528 9211453526724672154 14796721380668229740 12177212717221397547 10200860851187114016 6387218287685008918 13682134165070347062 2520455758363181141 6429638716273817466 4463857602242913528 3657960205936604795 16607143509714726605 15122398313637569725 15358535505498000660 13980482431975594821 11349350349436051240 6121197878412700693 5501938616075490347 18148874859236946501 8729890133925970096 7223471839259612594 15391654529923975374 13808806817001790094 12636821318677606294 6641108441684798533 4509859660558105830 7388916461316400828 8288962031716819014 6053268143007604835 10354447540451521688 1766202940809058484 18235895617861994829 1632603474709203985 6900432246562583643 16880257202471738029 5502014520866142779 11780920825638290345 251648494854409892 4599613236594195082 12411869630989656355 3715433229354809387 1026744909339459283 4525325041395844842 4563032662283103077 11908399067532535478 9743846045692726571 13443964836902822972 5251778060977989417 15233704444007825631 5310643228777698535 16249263178168713083 17936219140004597525 4536086035316923608 1548185965048609053 11630104402144660661 2761092876739050980 9900201909263677131 1228669129383594043 18134156678968752260 3818832816445575640 10644172242909551402 4948652725197446067 750225173912788570 3767027028377572554 6343165769594942681 855175994246713101 10403247355047984865 6092441788481559199 4096047416761480897 10875106939953056378 8466604653636786782 16677334066402279799 7438698931519292597 540214075504809906 10775982631594596299 890018118444828008 9628704492964386739 14802456864181473106 16547542023564332853 5475140517884281462 10034304015840178451 17725260289038204232 4882414169749638217 7719676084678008689 15997461596264473169 5644253638727328940 13361726405312811266 11201681878961333699 11696034991868276730 17621730697320569963 8556091212585016082 15587369152051464227 8916393368405406144 6229993369318064268 9507627056865142960 1095542520670215569 17948016522018987436 15253986222525052901 9618152988251301347 6740932170152890814 15744488688679062179 317474818610572281 7706636102487965069 7612218973928066790 4618614818699516565 17384546760490891588 18364676500993999564 2825226339503938788 4577614245512139404 11784662213448613684 9733996931780565572 2859592216806003934 10451134868667100976 7532188086136627586 13094378675340958892 11349314904408278176 9281346257389003892 13782974641522425547 8135850060338478365 4578735358300240877 7372207287470959148 3729825447096297684 9773746961980834686 14081198186464561508 9036680085783415370 4290579002729998794 2973253033988850141 14496805785298090597 3804519622977774302 6817791954924396504 1945099474896204486 607793539836149787 14600671631944324013 4622719838399945889 8964336061821413979 16372575236817382420 3340046531137163116 4119449969541016385 8404121530603369430 7050150707875893521 12967515233263197905 13770465459215721327 6403011358900471234 3625160684583967872 12146017233201122358 4406978130847632390 5846069968280284390 3914637136587334658 1905590720990945163 17369247743008866907 18249078816798588819 244837305039868849 15187460515425621407 3216504593888630795 18322389696833041807 11146450757953221778 11554877583087650898 1357133734209882169 12947278161250777163 7767904042238467190 11590568022871982232 12852710176430804369 17859565190917081617 1813467030657546941 14754253108869354155 9246785081955640706 15967429381599889505 9181867016848374380 413893818837718497 7868657503675922909 14174687103988726231 11834503734717871056 13518625324654062023 1525196646040527263 1052257025524306711 14227475918068435101 7077381920351499571 6136105946552647484 4979486559705995725 3837147694427505926 491582720387337567 18371227331907632365 17121776428583530842 10564334627221752971 10475152234378307423 5874667323138653042 18091284302028745855 7868091210464447986 16455732131507560625 5459136007262969067 15972272607197920502 15767977774424909270 13685453610134105878 12632171253070523062 7773440180854530841 8375980774712349055 4779727257767324002 8965995223414900860 15643589991476950969 1655005526690720220 14256482572471903750 4208316106683648031 5436193018728943173 3003299057006872680 14683311430333004006 18202273035575180776 9246593035013147364 17842260933207498511 17738673158395583363 16774843641781353546 2759346088533197501 18123301736981914767 15826512535973369674 7431311337660353586 15679042689128047349 13858631097176444554 15296553436537163743 2735769452115292561 15015599208400350750 6112565671108073752 17446459851006531790 8478529451970120954 15489364163725922977 196
next_genome_id: 10100
next_species_id: 35
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17]]
  splits: [[0, 6, 8], [1, 5, 10], [2, 5, 9], [3, 6, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04461043308962709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2709454681052517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2787799515194953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2833943275633182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2588710831123007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8067767348213514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5634771579679353, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.216429213994393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.74644988069676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.534114330026665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7340464805505116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.843673439930375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8956784973599683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6154238176539186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9723594724654008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40987547776838196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9754819533969523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6347502544522627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6600360937316871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4874283288785954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4170821080918159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8122705989934875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1338263007770608, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8210465399833387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8447293443615105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.022925842174593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3916208817874787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3488387483461324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.214916921305401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.033099646286178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8750698902005192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2270161906918973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.094270524701774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052712351161307014, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9208432685906844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08783399595924712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9975822287064533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7073178086648757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.293073246089951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190397735618576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.683512519520965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0943559420680837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9366263159901195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.970621991312295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4639960700077812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40987547776838196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2709454681052517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2787799515194953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2833943275633182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2588710831123007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46434208395292637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6789842796302695, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9524688882702931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7073178086648757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5073600285378714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7340464805505116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.843673439930375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6154238176539186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9197456172356151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015897662560033166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9132929145823772, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9570604890234904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.716275425810906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.669297463034172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166955657488195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.094270524701774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.746582070128511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.098839894750737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9055137600821332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27640815021881854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8112872147392238, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.302217557994519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7845152978816903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.022925842174593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3036638759688728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3488387483461324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.214916921305401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5107887968353264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8536774679232422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40987547776838196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6211505824467585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7340464805505116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8409187535408531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4172647375139893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.263086112467026, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3093804581249967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8035718742493251, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.716275425810906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.293073246089951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166955657488195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.094270524701774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9366263159901195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3523686793230023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.720592225357711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.669297463034172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.181925212357045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.511650914500493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18178971794676457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3523686793230023, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.816376812708375, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34848699483463513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2709454681052517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2787799515194953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.403453944707827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2833943275633182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2588710831123007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8067767348213514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5634771579679353, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7073178086648757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.293073246089951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190397735618576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.719249926381684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9366263159901195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.372666465400647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015897662560033166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450693187292884, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8029846511180979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.538681725972878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.022925842174593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.883437272330468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08007233028096689, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.562235966011295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7073178086648757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2646643903293096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190397735618576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.896031554772388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9366263159901195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.372666465400647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43732084550552147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9132929145823772, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.720592225357711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1131370440983575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0432685530431263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4621026004740658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.43547359149015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6683880687617438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.475655735439237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27472466068750634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.633717113953374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49884274731185885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190397735618576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.719249926381684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9366263159901195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5175920864523453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5860671338148546, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40987547776838196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9754819533969523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7340464805505116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8757410875513895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2833943275633182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2588710831123007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.560543274465609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3104498486591436, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.077305885179976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6318591640068757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7075037142181375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.241471536499125, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7602641610619965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.43728418680644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9463318155792022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2083315978141629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8386400477376872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8983917666146956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3843081691698076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.371391067252801, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23492472189661417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3974365648069942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0035231152183360925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.882221279467164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6932072704426081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.687254711554385, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.077305885179976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6505553122143856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2890530290844296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8829703053749338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1915110997608096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7198217085471516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4044905692328171, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3034922135142826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4786916199105862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11220105792838724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1552178974298226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8152534862070315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4545972214969247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.016924662651117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0035231152183360925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4212521027769568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7601024205737308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.443492379439091, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6859323530855203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5445478090430125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1552178974298226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07741823353002308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3109186137836476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.357244837099136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.826847867877214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.9705015699776975, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.363631123436606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6714436142600293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1552178974298226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.077305885179976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6318591640068757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.002258297753499, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.077305885179976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7602641610619965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1148073049656857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.818451414298604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1829779975229946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8983917666146956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6128410514355034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.901485284659647, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6664642935692235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1148073049656857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5193126319458583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2083315978141629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.149804960879093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.791226319564709, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.077305885179976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5753061907891528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7292065037918094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.791226319564709, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7077380796389263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4252924952428438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.927305538371814, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3768764962999702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8677890776745777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2083315978141629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7077380796389263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8983917666146956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3843081691698076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.927305538371814, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3206787768888395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7602641610619965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.056050942376644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.818451414298604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1499997367036963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0035231152183360925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5776805886287013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3843081691698076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.371391067252801, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.818451414298604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02315621670676493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3065530293095727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8983917666146956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3843081691698076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.371391067252801, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1781597566295097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5679934182348407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9430918445950971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.952250986871645, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7773538544385453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.553629990507774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0035231152183360925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8829703053749338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1915110997608096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9709751547396501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15695345600556632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.303649629157022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862637133081494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8829703053749338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4238384205682906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.350802995881926, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23668222589424137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1557064672483746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42200718091910905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5445478090430125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08038429456265983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.500922214401677, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9850465485736175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235549811173251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4403148928628657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03047970748659712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.081289980002655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.654091738046983, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5111805780255578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2957304616767997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.920328628226389, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7954900556935485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7200968996146913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5935057769566473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7075037142181375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7200968996146913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22985424481946715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7075037142181375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07501663911040923, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3166620136772376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0474966896546096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863617130075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8812714964240396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0474966896546096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8812714964240396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6757610008601482, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314078430982842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0474966896546096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3955645999506674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3709067144940414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5152511385766898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6111149044776709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0356811940780257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7200968996146913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9160947656776883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3544054248524797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.654091738046983, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8958325973933651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19806928197227136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7200968996146913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5935057769566473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37754243734644355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7053803820578526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3722681256997786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.654091738046983, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147669441995217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.393783419020476, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0356811940780257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8752384362686119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7200968996146913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.057120794133909025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6531933388615718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6005859912069663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7075037142181375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.654091738046983, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0474966896546096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6226684181901361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6789921500213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8812714964240396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1708156078156964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39315958105381604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5207859845008826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08446295129057843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9415661803030866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0474966896546096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5556117266979324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0257636848566645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5054472955139693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4286916548106656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29285126897693814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8812714964240396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8506059195797839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.542839377317242, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.538289818036982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.96237769158452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9140302503684532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9807001506411872, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1468310037042278, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.678705216337236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33425774670457964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.456827915595081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.139547411742412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.95905999024472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.420200285518956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.804853116399917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8004569691613015, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8255195175207759, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.874848600661404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.931654319671561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9172266420220243, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20708013578348683, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1159631666547623, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12623792972391568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40060688493837526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.00049787379311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5977239183887421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09840290506358434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44647829436731257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4259261757860044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9249022072810424, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6393428697303505, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06638809720022659, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4473587774058592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1157951987575334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1088052814414726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.575307183471369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8642956175426176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7246164662445911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2982457546639008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0991483814836589, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1760981476121727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45593075489943546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3162317726242869, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3883636315125736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19999769415189822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4668871778876111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2971783739366436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8613332337485993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45754912333987724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3386124536015864, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9228886011598186, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34940487718007945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5372832065996644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9449339870779916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7872380216642766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.382257771199205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.227317555794047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.617298339881025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.831619549104863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27438688346967033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2873512649698247, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05203588855390062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4801655369510693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6697584877121996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05005448867802567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.320348570211582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.470893209642819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9386079423239726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6204865261466568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.724012076483157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49299710713951095, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02495052966557898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0740349855933569, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.584442702560227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0978340359123275, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5558055354617466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03861466726691404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7547392331905964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0740802604674022, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.9956963149038962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4974222720093393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.406592751937028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46651045395590235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.9301185692971319, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12857436778689268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7548294781571634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4756710475460466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7968114020992371, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3223508601431107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05779440456198204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36596765026718703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.580071369528831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.102781400954979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.7505534083546985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3989860563578598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9556695289849335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39303393940355863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4373728273824603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27631164620783444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0058884133153012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.9141975235607855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0318049809459469, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.744658529751956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.334689959954442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.2835648041827068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7780799419178646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6833211906511172, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0208444620847823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6092332182253524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3822266247636708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6827164931062937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418547068337455, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5003695234400924, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6241589068824709, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28532058382421277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7679237079332545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8276645631417043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8283456577584953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3993972030893689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7550249217684419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.526324246611015, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3402645646975939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3513046744912731, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5937089254913247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.745177102883459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4893725177548489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45481962861519887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.737104854262921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9732091671282008, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 6
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10059, 10069, 10070, 10072, 10075, 10076, 10079, 10083, 10085, 10086, 10087, 10088, 10091, 10092, 10097, 10099]
    representative:
      id: 9928
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1690117374343156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.8665470502045602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.9754819533969523, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7340464805505116, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3488387483461324, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3683071676590746, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.154209104057236, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.547870642419862, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.14998626649297186, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.40526967228510724, enabled: true}
  - id: 29
    best_fitness: 10
    last_improved: 87
    created: 86
    members: [10020, 10021, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10033, 10034, 10035, 10036, 10038, 10039, 10040, 10052, 10053, 10054]
    representative:
      id: 9941
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.5629389895542927, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.6953764536573495, enabled: false}
        - {innovation: 2, source: 2, target: 5, weight: 1.0257836794770014, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7066627588927434, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9967708205619303, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8991506403806887, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.19220395728542777, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5349459043834093, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4135488438895023, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.367741259692511, enabled: true}
  - id: 32
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [10022, 10032, 10037, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10055, 10056, 10057, 10058]
    representative:
      id: 9992
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9359082112802446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5102174049142869, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.810031004658594, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.305025114863747, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9656856536748712, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5162903158506995, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.022729058369142963, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1552178974298226, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7579447830018324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.841602615111749, enabled: true}
  - id: 34
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10071, 10073, 10074, 10077, 10078, 10080, 10081, 10082, 10084, 10089, 10090, 10093, 10094, 10095, 10096, 10098]
    representative:
      id: 9904
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2674473288486287, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.320478263368723, enabled: false}
        - {innovation: 2, source: 2, target: 5, weight: 1.3564157059084585, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6710989321609042, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.88993626173128, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6654684052480986, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8617194841811381, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.3438377383135602, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.13101242423989795, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8837517896307635, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 613
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9444017182004931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6411381390180543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25929576161836465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.00229110789178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9003158228200847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3151951216303817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9683092996168918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49183872186582145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0320398128975303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5765444092279968, enabled: true}
history:
  - [0, 6.751606492250157, 0.1022601826184037, 0.7069303580381976, 0, 89, 1, 6, 10, 0]
  - [1, 8.818292264717247, 0.31914735644466746, 1.2618753169416355, 0, 133, 1, 6, 10, 0]
  - [2, 8.818292264717247, 0.48708244477827634, 1.4080690591335403, 0, 200, 1, 6, 10, 0]
  - [3, 9.811309719103214, 1.265885065156675, 2.0785851312133548, 0, 331, 1, 6, 10, 0]
  - [4, 9.987670870018992, 1.6617121158004518, 2.303558736418036, 0, 499, 1, 6, 10, 0]
  - [5, 9.987670870018992, 1.8352082025845515, 2.410067016807114, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.4528041042296875, 2.9039918132765172, 0, 613, 1, 6, 10, 0]
  - [7, 10, 1.9044530152050145, 2.5452328545257035, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.094461243690337, 2.72423265631484, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.498350095808287, 3.1906687013854746, 0, 900, 1, 6, 10.01, 0.01]
  - [10, 10, 2.3417153063109044, 2.580106878062156, 0, 1000, 1, 6, 9.99, 0.01]
  - [11, 10, 2.157924659101344, 2.5811886968852984, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.273389842104835, 2.6758235947520794, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 2.4020493078652474, 2.519177412821658, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 10, 2.599064304506175, 2.412952897205731, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.4875946841395744, 2.686592703970934, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.3603037366412867, 2.6043490812108305, 0, 1600, 3, 6, 10, 0]
  - [17, 10, 2.1468145209006493, 2.6520589261842913, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 2.16025697164392, 2.5777897119040767, 0, 1800, 3, 6, 10.01, 0.01]
  - [19, 10, 1.8345948041722338, 2.1813229857982184, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 1.9569398942295093, 2.150056767732085, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 2.6117383765433266, 2.5840960362020047, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.5205348420747065, 2.3741250201834374, 0, 2200, 2, 6, 10, 0]
  - [23, 10, 2.146902229392839, 2.2499232886303413, 0, 2300, 3, 6, 10, 0]
  - [24, 10, 2.6810021103108648, 2.722643048136679, 0, 2400, 4, 6, 10, 0]
  - [25, 10, 3.0003866809112996, 3.144578699797944, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.7589747464045735, 2.8477701157384745, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.370685965741706, 2.524449535177834, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.3773168201553743, 2.4707714975820205, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.352811461359145, 2.5570232040582033, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.1901394131709147, 2.4423942730219412, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 2.6378543344821805, 2.6035906932040835, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.74852606933663, 2.8512878725230433, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.069662581222723, 2.432009651806441, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.025446435302295, 2.288070137121444, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 1.996194531379659, 2.085482509112642, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 2.1629647821958273, 2.6482862000267615, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.3712406314529937, 2.841991776514444, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 2.343604857463517, 2.5153562660162794, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.4304889863631636, 2.5486943558212043, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.466875049213204, 2.9342058360026195, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.303273117236546, 2.534944857059556, 0, 4100, 2, 6, 10.01, 0.01]
  - [42, 10, 2.4021406131815373, 2.6693940809311894, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 2.2162511412024757, 2.557863172277892, 0, 4300, 2, 6, 10, 0]
  - [44, 10, 2.2181412359959034, 2.798655720075981, 0, 4400, 4, 6, 10, 0]
  - [45, 10, 2.2835710778396723, 2.7032058638909238, 0, 4500, 3, 6, 10, 0]
  - [46, 10, 2.057884136343262, 2.569489606994037, 0, 4600, 4, 6, 10, 0]
  - [47, 10, 2.4278213832203024, 2.9279169159266485, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.5770987789689122, 2.1767595500567523, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 2.7623472752268134, 2.8075677855223873, 0, 4900, 3, 6, 10, 0]
  - [50, 10, 2.7914251905139413, 2.7344517007579485, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.1894502249223056, 2.340438100682153, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.7528710941842867, 2.0168144307246396, 0, 5200, 2, 6, 10, 0]
  - [53, 10, 2.145159544906511, 2.2982344655356535, 0, 5300, 3, 6, 10, 0]
  - [54, 10, 2.6065869699469824, 2.3999533558245933, 0, 5400, 4, 6, 10, 0]
  - [55, 10, 2.6858200734066657, 2.7187323401712216, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 2.9904529713336188, 2.9394530567653714, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.805318737163165, 3.1252779099854835, 0, 5700, 4, 6, 10, 0]
  - [58, 10, 2.7569444001187544, 3.0928465979348956, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 2.748904385799721, 3.2428352522192334, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 2.7142564560222713, 2.975056005506801, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 3.374305361302608, 3.27105626750712, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 2.915546123827345, 2.8315113330650457, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.4834942922311125, 2.8855413089866113, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.3953443145378355, 2.879256123006327, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.4180836266986314, 2.8377530760897622, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 2.3487175517465353, 2.2954928655307545, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.1562737308769058, 2.398813086427431, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 2.11595400148728, 2.509816981250567, 0, 6800, 4, 6, 10, 0]
  - [69, 10, 3.4236951912612232, 3.390607841553142, 0, 6900, 3, 6, 10, 0]
  - [70, 10, 3.0349752679931097, 3.392179400424579, 0, 7000, 2, 6, 10.01, 0.01]
  - [71, 10, 3.026876376533061, 3.4364008039851592, 0, 7100, 2, 6, 10.18, 0.18]
  - [72, 10, 2.510727541742124, 3.013888932795929, 0, 7200, 1, 6, 10.2, 0.16]
  - [73, 10, 2.4427771418942417, 2.9997159583119264, 0, 7300, 1, 6, 10.14, 0.13]
  - [74, 10, 2.5727559158260385, 3.0583191370367175, 0, 7400, 1, 6, 9.96, 0.07]
  - [75, 10, 2.6145708285517695, 3.2649695217420582, 0, 7500, 2, 6, 9.86, 0.07]
  - [76, 10, 3.1532114515578242, 3.5011973358304664, 0, 7600, 1, 6, 9.76, 0.03]
  - [77, 10, 2.8270145181507775, 3.308253612896308, 0, 7700, 2, 6, 9.76, 0.04]
  - [78, 10, 2.0778379214590346, 3.097922838666706, 0, 7800, 2, 6, 9.83, 0]
  - [79, 10, 2.266880051543607, 3.2390840460622745, 0, 7900, 2, 6, 9.82, 0]
  - [80, 10, 2.765090971303199, 3.2618664192405356, 0, 8000, 2, 6, 9.86, 0]
  - [81, 10, 3.280919763083215, 3.730583306587375, 0, 8100, 2, 6, 9.85, 0]
  - [82, 10, 3.7007584081253997, 3.8715945048515157, 0, 8200, 2, 6, 9.78, 0]
  - [83, 10, 3.9552661001753706, 4.073228136882908, 0, 8300, 3, 6, 9.71, 0]
  - [84, 10, 4.157214890205221, 4.115717778861865, 0, 8400, 2, 6, 9.56, 0]
  - [85, 10, 3.810902055928122, 4.0499656155543615, 0, 8500, 2, 6, 9.65, 0]
  - [86, 10, 3.95546483423591, 3.982719184730793, 0, 8600, 3, 6, 9.63, 0]
  - [87, 10, 3.7521222662475173, 3.8387427767339615, 0, 8700, 2, 6, 9.85, 0]
  - [88, 10, 2.604165926964058, 3.2782250611755983, 0, 8800, 2, 6, 9.87, 0]
  - [89, 10, 2.9203525643447406, 3.623503748163324, 0, 8900, 2, 6, 9.79, 0]
  - [90, 10, 3.83770191565127, 3.650356947329545, 0, 9000, 2, 6, 9.66, 0]
  - [91, 10, 4.001746142628658, 4.075187925018561, 0, 9100, 3, 6, 9.73, 0]
  - [92, 10, 3.844968505494778, 3.88370251848284, 0, 9200, 2, 6, 9.65, 0]
  - [93, 10, 3.620560358047596, 4.053189048936096, 0, 9300, 2, 6, 9.71, 0]
  - [94, 10, 3.4060773313360486, 3.8436075493663995, 0, 9400, 2, 6, 9.65, 0]
  - [95, 10, 3.688724085434788, 3.9277990496929647, 0, 9500, 3, 6, 9.53, 0]
  - [96, 10, 3.125958452712275, 3.5575392701964956, 0, 9600, 3, 6, 9.23, 0]
  - [97, 10, 2.4135018848648726, 3.322469842731878, 0, 9700, 4, 6, 9.44, 0]
  - [98, 10, 3.2564753203579966, 3.564124448526199, 0, 9800, 3, 6, 9.8, 0]
  - [99, 10, 3.518925466243782, 3.842936787119224, 0, 9900, 4, 6, 9.79, 0]
# checksum d1591f7e734dfa4e
