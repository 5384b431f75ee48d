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

rng: 15693054413893519331 8282855694211926200 7347641150921506681 2380205698410981737 7524201223791690905 479335217816343612 3201255622183773374 6079910029994851168 9234108764927977084 11238237849201716071 44213122402377323 8604639284208760243 2843094741221670392 7498568051520825443 14706059943133824551 1039195230941090864 3324421596362665720 2868332849180252236 13137942097741280653 1826842567268460973 1081887505966712780 17630318683568156851 1399296560994100112 13546930333316987588 10574946094956770562 5226084187303165405 1405898086218434435 11525928883892171825 630461503375387768 8087313112704446098 11025945067412181754 9320257219315380566 9667420673887477796 10470486189693885529 17169454797407359164 10278104286030406123 2302656899879038779 10750830533665219789 3982192840625497578 16457242552138223932 13689144089659927269 4880622294021942186 13949089754425345041 16501935657730045629 1540128424155209402 6386796595214193571 4935991593092101493 5465624312829527231 8525843685165063828 5039996110809013686 7749976499519855424 14521485993018484275 2153548392513852206 15709223458501106586 4905079746806590139 12811724742844457418 10873926362797892922 3257778906215580484 15064258791314293400 7553596639720690433 12208100285636985754 679259155674111626 3738678984821297770 241023331567879200 11944698443144448169 4332876246199126494 3405561694630381943 2151611471153646410 3964134397910904126 12258263653486708280 15406457177573793678 9698281798189009474 17606811400010946543 6406625556408833423 5859431793382297967 4391049333957634773 10794161189286368359 10084634454969530954 10873499302675807239 9348200116991673741 13647429574505970246 776619096695518390 12524203556617436190 2201143633172344441 15045490493090725453 10444257519174964604 15198434202013716513 995704711053273450 17604345765456910638 9942064041155674193 13966230033169416150 11758720855254909131 2720104251907659637 9528863567879570599 7960135686649360217 13779447579773752354 17399985556528182363 8365242016332581582 8155229498246433988 6923066578465708601 6348808995524595338 6050107716841613326 1851717049362476997 17611758270023336912 13445157328428429963 13194460541042713637 12050088048387649900 15230579227352504698 16758830582641622620 1359202604758541246 14986307914273327762 11876760800184967940 5244560854634124643 14636775417152128245 12944489829932760403 13084439085330778253 6508936831575059534 16641878828728548062 10273641534801369683 8823180347313070813 12531246287284097385 14547170356264055788 15848815930698609225 10783624320812114271 10638953308803330372 9541612520183776909 2321972548497903744 5004036121283404620 17251407490567109936 8854297794424021428 13656386746943249857 6389773953539325850 7950765171173667441 12225766173447155694 13053479146515682925 1841364513446394448 7419113722119137476 3083717516952456362 11306182895730601376 16188441225790382071 16856323215419407778 5410465288498814066 15646574108743983707 4460692392080076986 4826849569953590657 13835123240549034627 1726591200319198195 18235018171754657458 7162140646078568352 12707375070189889277 13959443771674003154 6181818509965318023 9349773299506989658 10278537122511512067 2992607790183695915 9964382916556585527 8407473449954835313 445719755946977044 47295114608602895 12753522921603467600 15843221691916067897 2882698625411146651 10243131975843484900 15422788737976130295 11272481570864602758 9633949435364130709 2787136088593663826 14303610261857704686 5720538496275649478 4469519084907000732 5282503898569754579 13043890464392437547 11303703862853561342 10673207408427473351 14232468580047538412 10506425741586642204 3609015530852177020 8401337769186508649 11537455995802276863 13285462394259667905 540028888532918795 9555394507964982337 9809579297227661851 16430213717201510231 8171705268528661596 3809606508402497097 303172571045115299 5555175435772509925 4430495423593532127 14985662170038009270 8903086181584311334 7719683047310357661 15337808356369748816 11259409829274081190 17598784091189082916 1058311806835433587 15769097737443009621 8034679628149318612 3962924374980140527 4312922811174489709 14355390219482472636 16383362185658241337 369221315526196463 18330253297273006709 3042804661189481702 15470899535641923980 2990682526905181175 6060160233495023840 13738314428788623367 12826318666479829706 13345010616650967247 12867761201523672937 1030610383982540974 3175967342078612817 10859476859192863983 1870421776358295605 283823468688779979 1250272678557962744 8025522453984161414 12770206625201263172 2718687335530635016 5899010910166195439 13989062013017111476 18191120074855733313 18316484800739677403 10820124839665606883 16038141975732284880 7800389618540130175 8299807903153779390 17200093159280050377 3052412506114338012 2367298319588555812 17147331322867818185 8814619608092115352 10900208344106094694 10470373412635202327 6612098937324909543 3141012288352205044 1997604087457306928 14255016920036608876 17531765428557605600 3834738963012741003 14619972865342989640 6633975707197080444 5713457715037140501 17097169304911594995 6789179300993111034 18258780543408147296 17599909867017342743 11572529738967076175 12503949501612399667 14817203607162150863 16720814620651646020 962409527819417356 9649758988607856255 6483903075931941280 16224799381820562493 12209943814737077483 7013650649077494072 16697091974724767542 6194176115758584993 10844151987705033809 14145330027163845076 18074173880727990963 8624658446147905166 17738000379707703982 14040233751530139302 18299971992671371054 16731873976088618192 7935289934168772825 2885482201868013206 2558735864590087523 16555090914760011925 8558905349671047252 12711360295836823799 7997145859626798716 12528618298446658939 15407194867871389813 3501483161572212807 11249859593815670155 1179537195598490594 6596992261658703000 2150498118320868690 10108140716018104055 2609176081550213395 9966047927706882903 7945978205218696388 6502630496611471952 3267537757162864870 15222381816310376764 2053324250579780271 6177359997635663266 1239847915123208549 5500651674941163346 3673210948020476221 15454242179745998668 5483754028669336168 9700463950853561221 8002452225053298284 2020698104624679172 2581461472037269522 5588648284705670653 16263073641552052404 10256025519915415536 7768336655852726615 8687169555258236695 15491439760152342983 6919735747377685415 17568931442912119670 1709018596689798484 4948671226729703606 1259438922372120623 149
next_genome_id: 10100
next_species_id: 103
threshold: 6
innovations:
  next_node: 16
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 10, 16], [0, 15, 29], [1, 5, 1], [1, 6, 6], [1, 13, 22], [1, 14, 24], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 12, 20], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21], [13, 5, 26], [13, 6, 23], [13, 15, 27], [14, 5, 25], [15, 6, 28]]
  splits: [[0, 5, 10], [0, 6, 9], [1, 5, 14], [1, 6, 13], [2, 5, 8], [2, 6, 12], [3, 6, 11], [4, 5, 7], [13, 6, 15]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.16375814300029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1720059890047665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4137560630198887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9347450180633956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35740497094760226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.596033057313537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.679699546460496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16180854354351107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.1551038534795483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.774952080463273, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6862114404999216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -2.221367270476855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.6550244339046338, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
      - {id: 15, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5522663395439781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7711306423697072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.8937625793610464, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.3126464677168252, enabled: false}
      - {innovation: 27, source: 13, target: 15, weight: 1, enabled: true}
      - {innovation: 28, source: 15, target: 6, weight: -1.3126464677168252, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.071686964713031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5832415182271038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.107232534791078, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.33544089507604635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.928349383658563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43759924579115905, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6657330050772424, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.4875641825741801, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9386177225126355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031111398100010956, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8996188301349397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5357870998623742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7812690246615455, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.253939446779597, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7170639755132737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.237540119311213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6178966623507707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5832415182271038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.213751088212151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.244138264300384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43759924579115905, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.4875641825741801, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31557571216348235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2028824393508941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1954333417648084, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5832415182271038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.42771729471164, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584433341939515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33441857443385337, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.4271197646764457, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28487299022731677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1678342506870254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5832415182271038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9580666541059943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584433341939515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004779515319400629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43759924579115905, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.4875641825741801, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13850161830510754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.841114124467974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08606486756112225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9789962281728313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6521714219087591, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.8294613657760845, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.6739893695515667, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6024241773287438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6084375404449218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1322540193143609, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0829062554896027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.688600193840617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3046467667560195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6382671036675278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.071686964713031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5832415182271038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2048471815480806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.213751088212151, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.3528496733388841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2708840316244618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.768825623718525, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.42844586185086764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4316348367404005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.072679947748716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4705757227381666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.081012345248824, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.781048150597328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.1422880123753236, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.2005744303500323, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.836129924095834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09174272533491348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.06129319211662526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.51447247373254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8287293709066859, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37712611139086377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.1003618539279039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.783449500016228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6492395694375971, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4541202884465334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.46504639851823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.011698453577396961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.111393633785463, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4091890599975565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9982922990639003, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8924605184369988, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4367225212486494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4140239031894879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2559530612180775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1969427835010076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18429202828302887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.3938694372400504, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5670355293639122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6362850308215786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8607847914969415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5214794431793562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8237409929173606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7080467150045564, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.5102643402599105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.207543423209426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.3903058569737359, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4718307154280175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9400950103395014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.647883843944909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2559025530283434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.895013728355332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13725074746271101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5325225941018434, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 0.05140907397553146, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.87934851317878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7600589534973856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3613685481121113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.774202712154416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20800247385704768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1162877542448989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.391737696652479, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.9281555848119747, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14506713178080366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4330350078004197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35040899703779516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.208751805426342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8455971749586445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32030099289430236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8266122126419284, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.6176646582355922, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.21947648147669585, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.603661306281804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7311012331660627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2559530612180775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1969427835010076, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7563930515013664, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.6305071163565954, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5366023650526675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.626503513116334, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7660101431832915, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1162877542448989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852302537054353, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8141025016153787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33014912883582925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9097458944537866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.365069580012747, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.853267631632959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6779443038927767, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.0073458035612326, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.261598649411038, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5054207397321333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.353705372457237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35040899703779516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7660101431832915, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.0227995346553194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1162877542448989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2729563518598255, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8757599923604478, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5670355293639122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.516482482074544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1244598875582001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1748186234879712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7660101431832915, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.6455044452603163, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4367225212486494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16243917462085422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.774534693474104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2559530612180775, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1969427835010076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7689767790073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18429202828302887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.3938694372400504, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8107870782826359, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8859700617426463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8237409929173606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7080467150045564, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.18849410083113893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2254693362749953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.816336038627834, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.3903058569737359, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.650942295954768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1969427835010076, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18429202828302887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7563930515013664, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.104766121359258, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.211281077918188, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5366023650526675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2404379354735102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8859700617426463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8237409929173606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.201478961816608, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.8455971749586445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1162877542448989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.816336038627834, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.6176646582355922, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.282247558363394, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5366023650526675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7056246077753286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35040899703779516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7660101431832915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8455971749586445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1898967361178811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3937030357042446, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.842456057760721, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.9559468422589517, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5480714111586749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5670355293639122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.175064402952755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.538325309859451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6996180195386943, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5050851992950007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3798338851991345, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.3524125073183211, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.18354223557794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8859700617426463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8237409929173606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.747240459271355, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.14064051915118658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2254693362749953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.816336038627834, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.3903058569737359, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.312481622533359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49410942865106333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7409111762556426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2404379354735102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4585180311769796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26256294808387015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7080467150045564, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.14064051915118658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2254693362749953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.816336038627834, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.2523805842150165, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5366023650526675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6087030099692531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35040899703779516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.201478961816608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8455971749586445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1162877542448989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8266122126419284, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.6176646582355922, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.0818497387251407, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544117961684351, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.161114274001758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0136443441950393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06339916355779132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10852480709807488, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.4274935715339638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.584770328567718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8238147914916882, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.199730571743825, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12261651491705639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30824737674704195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0134826920166424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10852480709807488, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8531969381550706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6579308624386833, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.199730571743825, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30798352440758625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.078840972911049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40526967228510724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8208116021370573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544117961684351, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.161114274001758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10852480709807488, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.584770328567718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0080961620415354, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 1.9287430825029916, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.2384416841215269, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6581649439617507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8165416035225593, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.161114274001758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11453223222263065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4621026004740658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6518970383535383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10852480709807488, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.009481255748196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6579308624386833, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.199730571743825, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9421479493205216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5334263367300786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0266540559889172, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.1042259494526863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3543124228092196, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26238747901789167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.541025915124216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2889422146009686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08930686418909439, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.584770328567718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02016450157675831, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.051272406951944, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.223271264493108, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23708052206226599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9279655819988346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41483571244057793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.601644740735247, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.161114274001758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.3925230012611904, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.342084847870636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6669348608744423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10852480709807488, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.584770328567718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6579308624386833, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -2.199730571743825, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9431647161456562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8620722601627839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.151055879891674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5879799901136582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544117961684351, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: -1.161114274001758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6114177362051985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.4206406186762397, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08747435308300888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.666366433304854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6187580585375553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47438258387176474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7089790356659034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03914562004419131, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8887374151958989, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.079422030356326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.666366433304854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6187580585375553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49124934920974095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.4125424923210618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2812545526645558, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3209754364287156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.666366433304854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6486219681012595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21341247687426723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0220343250047406, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.075323070792176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17771221276113308, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46578860722129545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.246897223720026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.736816209271541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21341247687426723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0220343250047406, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.075323070792176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6621284358103159, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.88575147137844, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08747435308300888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7256809062120841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7524566996827309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3377615250613872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21341247687426723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22073594996025736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0220343250047406, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 1.349464257444966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.075323070792176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03914562004419131, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.916776399040655, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6423589919175403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6067087587499724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1819115336476322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2662770240336034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5852416447475075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.654243914039454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8590874215503252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2490185019545026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18664754178551768, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.4805711799996653, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.253154480162971, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1275467200494327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0026079679006497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.666366433304854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6187580585375553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49124934920974095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22955237977047838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3611842852756333, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 3.1108851941413755, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2198812379951411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.666366433304854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6486219681012595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7559942963287964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7858411738422113, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.5691895243050938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5371108005274636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03914562004419131, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.7027728400856517, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08747435308300888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1819115336476322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7304334875403911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08973877068788177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.034453915963792714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8590874215503252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03914562004419131, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.4805711799996653, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45792555991114636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6067087587499724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9445181033181197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6187580585375553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49124934920974095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2770179837251332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2029443385225846, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.8590874215503252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 3.6537340483631526, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9203873949333748, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341204686139969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6067087587499724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43809765454638927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0297460640858536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7559942963287964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7285765613533124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617961210847627, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.8590874215503252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.075323070792176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2661891767400238, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.0707728375455492, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.71747239976806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.499964217081048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6187580585375553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49124934920974095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9051508549139022, enabled: false}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8340535981156436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03914562004419131, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48294452848299796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.767804898451383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3645766930358747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5811496195155208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21341247687426723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34326519820847623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.617961210847627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7222770021849763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6621284358103159, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.4805711799996653, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9337159837989917, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.079422030356326, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5150063524699762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3645766930358747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6486219681012595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49124934920974095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1793074517998515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.402167056143813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5077068796212624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5371108005274636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5346178074448349, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.5199309179322227, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9625929313951639, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5079267543252616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4372432387868085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7985710823844332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9900834312770248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7941547002193547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9906079469046625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2257379517282008, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 2.7064177523314346, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9997768827869316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5537784604889606, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5867764976877468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.039499460749708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0100004612174613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4151955833034699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.320304230445219, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.9155824920026966, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.317512667950815, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2685233046682467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.1921690043022313, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08972748072046133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17158614310457287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.404615151979966, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.3512124485983217, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03716257228923037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1792982122275701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0868997581290801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.36299815356617304, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9658355686520257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9900834312770248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8878560906199984, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.3512124485983217, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0631563910015016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1465713611876565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2715592372990265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8776474647754953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.880744652717803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.2880585811848717, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02375944844834421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.428264232403934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15696180586004765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5537784604889606, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0783242695494641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9997768827869316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5537784604889606, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9997768827869316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.205574647806159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.0226123550897475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9908148469630167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.799553097435937, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4382033165672461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.477163943472329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0251393117170706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7388235075554241, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5973999685793296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2458789858116175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.990193021792203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7766748317246643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1665752823564635, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9711763914514612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.7618242625024383, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.2494959024289218, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.132260657211198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6813817635931074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0072144440711583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4921901856629032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029119219717999967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0993675410837893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9106344220136602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9195666973847054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584433341939515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22432882085621955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3092417464409707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584433341939515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.776713549720457, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9997768827869316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.358843437295861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.061579738998373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4840223178269909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5537784604889606, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.544619035039787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9900834312770248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12529858078905387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4630019100693207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7141455540807278, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.316031122348291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0993675410837893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8203187216299546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9900834312770248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11584433341939515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4313413530809636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.8097145803003045, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9910333575264263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7616049149073143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.630436982326074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10862302873035685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5537784604889606, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3689355873036656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.605774651505344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8330849240731357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8430569297365853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8092814692302903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6431563605875636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3997865382462129, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07349914419942616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908646847017041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20091212139670508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9405528188201407, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.75071956509422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.838366924568346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9210429832487629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.562600237816953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.755357472703889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029119219717999967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: 0.25779751652419447, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6892213450777747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.745826510717963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8330849240731357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1792982122275701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22743441109548393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.3512124485983217, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.9170225270261118, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42200718091910905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3626157747553491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.562600237816953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9900834312770248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5235255813312474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1792982122275701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3654910087810354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.6386674543397843, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7360980466542024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8941293172090006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.538962935866887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1541588802842089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45883167750452075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26114236701436266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5040855252526153, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.3512124485983217, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9161692068011256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0993675410837893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7439513957554853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07779851447972606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48495874971754765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -1.3763714079535878, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -0.8151390008860513, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.874489331682775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0993675410837893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4611697913559048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.989441973021953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31039816347618626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17026553499066668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.7124516135481805, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5148306059763805, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.65379674459151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6424857879529942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2879957512314233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.562600237816953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7551335543899815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8430569297365853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1792982122275701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029119219717999967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6731670088757293, enabled: true}
      - {innovation: 22, source: 1, target: 13, weight: -0.3618754115363756, enabled: true}
      - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 6
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10060, 10062, 10065, 10066, 10067, 10070, 10078, 10081, 10090, 10093]
    representative:
      id: 9944
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 13, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9997768827869316, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.8552931947903777, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1080754913094424, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7200915194069597, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6208725229624623, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.7760811507801195, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -0.4842101688754266, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.09401540547107484, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9708247335276365, enabled: true}
        - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
        - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
  - id: 95
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [10057, 10058, 10059, 10061, 10063, 10064, 10068, 10069, 10071, 10072, 10075, 10076, 10077, 10079, 10080, 10082, 10084, 10085, 10086, 10087, 10088, 10089, 10092, 10095, 10097, 10098, 10099]
    representative:
      id: 9942
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 13, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.23558096450554955, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4367225212486494, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4140239031894879, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2559530612180775, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.1969427835010076, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7987784655277008, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.18429202828302887, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
        - {innovation: 22, source: 1, target: 13, weight: 2.2174766560808115, enabled: true}
        - {innovation: 23, source: 13, target: 6, weight: -2.3938694372400504, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10031]
    representative:
      id: 9974
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 13, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7279701170569008, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.15323118918909628, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.4208692694258613, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6129384094360357, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.24839245656913728, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7190634621846137, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.365069580012747, enabled: false}
        - {innovation: 7, source: 2, target: 6, weight: -0.7401198293926119, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4800936331724586, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9773837260580065, enabled: true}
        - {innovation: 22, source: 1, target: 13, weight: 2.1373472193964838, enabled: true}
        - {innovation: 23, source: 13, target: 6, weight: 0.9022137112388131, enabled: true}
  - id: 101
    best_fitness: 0.6103879226995885
    last_improved: 99
    created: 97
    members: [10006, 10014, 10074, 10094]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 13, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8911028040483628, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4205500004584727, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20816008545298592, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.06968581178632194, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.189680672726665, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7941547002193547, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.35183274668687825, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.5036977504853053, enabled: true}
        - {innovation: 22, source: 1, target: 13, weight: 2.9019082725403442, enabled: true}
        - {innovation: 23, source: 13, target: 6, weight: -0.7467423285216662, enabled: true}
  - id: 102
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10073, 10083, 10091, 10096]
    representative:
      id: 9937
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 13, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9793250401778753, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.162704503944997, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4695912831087754, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5077324547776246, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.5086045618973953, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.918010996733601, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.760184225440697, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.18357109696041052, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.33599338104921883, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7133080472236297, enabled: true}
        - {innovation: 22, source: 1, target: 13, weight: -0.012166353637553362, enabled: true}
        - {innovation: 23, source: 13, target: 6, weight: -1.5771731904126332, enabled: true}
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
  - [0, 6.751606492250157, 0.1022601826184037, 0.7069303580381976, 0, 89, 1, 5.7, 10, 0]
  - [1, 8.818292264717247, 0.31914735644466746, 1.2618753169416355, 0, 133, 1, 5.4, 10, 0]
  - [2, 8.818292264717247, 0.48708244477827634, 1.4080690591335403, 0, 200, 1, 5.1000000000000005, 10, 0]
  - [3, 9.811309719103214, 1.265885065156675, 2.0785851312133548, 0, 331, 1, 4.800000000000001, 10, 0]
  - [4, 9.987670870018992, 1.6617121158004518, 2.303558736418036, 0, 499, 1, 4.500000000000001, 10, 0]
  - [5, 9.987670870018992, 1.8352082025845515, 2.410067016807114, 0, 500, 1, 4.200000000000001, 10, 0]
  - [6, 10, 2.4528041042296875, 2.9039918132765172, 0, 613, 2, 3.9000000000000012, 10, 0]
  - [7, 10, 2.983719279272633, 3.1186124902008308, 0, 700, 4, 3.6000000000000014, 10, 0]
  - [8, 10, 2.77813823725519, 3.04901529939275, 0, 800, 4, 3.3000000000000016, 10, 0]
  - [9, 10, 2.350541535332495, 2.7622447108676362, 0, 900, 4, 3.0000000000000018, 10, 0]
  - [10, 10, 2.458639605900667, 2.683295818448741, 0, 1000, 6, 3.3000000000000016, 10, 0]
  - [11, 10, 2.376492662411977, 2.8511955712784935, 0, 1100, 5, 3.3000000000000016, 10.01, 0.01]
  - [12, 10, 2.3962723559463543, 2.7845836692983883, 0, 1200, 6, 3.6000000000000014, 10.06, 0.05]
  - [13, 10, 2.46429969153352, 2.8147275323312257, 0, 1300, 5, 3.6000000000000014, 10.04, 0.04]
  - [14, 10, 2.516957814499969, 2.9723589114754185, 0, 1400, 9, 3.9000000000000012, 10.09, 0.1]
  - [15, 10, 2.8679091426793173, 3.2863409652519464, 0, 1500, 9, 4.200000000000001, 10.21, 0.21]
  - [16, 10, 2.398359642074926, 2.7053760885026223, 0, 1600, 8, 4.500000000000001, 10.11, 0.09]
  - [17, 10, 2.7152465742407816, 3.181620921684207, 0, 1722, 6, 4.800000000000001, 10.03, 0.05]
  - [18, 10, 2.4670736547176744, 3.275449843716942, 0, 1829, 4, 4.500000000000001, 9.94, 0]
  - [19, 10, 1.7061766163714238, 2.4167540192320702, 0, 1900, 6, 4.800000000000001, 9.79, 0.01]
  - [20, 10, 2.1735343309399187, 2.843320374841594, 0, 2000, 5, 4.800000000000001, 9.89, 0]
  - [21, 10, 1.6559471957607141, 2.4100957082202763, 0, 2100, 6, 5.1000000000000005, 9.91, 0]
  - [22, 10, 2.658949691184501, 2.825717870625859, 0, 2200, 6, 5.4, 9.94, 0]
  - [23, 10, 2.1920334266743153, 2.8086758004342895, 0, 2300, 5, 5.4, 9.96, 0]
  - [24, 10, 2.2359470815059272, 2.7425859086994144, 0, 2400, 5, 5.4, 10, 0]
  - [25, 10, 2.411881448497698, 3.069199083414177, 0, 2500, 4, 5.1000000000000005, 10, 0]
  - [26, 10, 1.9152102437031489, 2.7473167160904772, 0, 2600, 5, 5.1000000000000005, 10, 0]
  - [27, 10, 2.287767593336463, 3.0418587103946284, 0, 2700, 5, 5.1000000000000005, 10, 0]
  - [28, 10, 2.2788931344924617, 2.6584377172192926, 0, 2800, 4, 4.800000000000001, 10, 0]
  - [29, 10, 2.327321903818687, 2.665280663240735, 0, 2900, 5, 4.800000000000001, 10.01, 0.01]
  - [30, 10, 2.8665943442239916, 2.74428467628525, 0, 3000, 6, 5.1000000000000005, 10.01, 0.01]
  - [31, 10, 2.6907618182795066, 2.941181299718774, 0, 3100, 4, 4.800000000000001, 10, 0]
  - [32, 10, 2.7171365145746735, 2.8093027725380515, 0, 3200, 5, 4.800000000000001, 10, 0]
  - [33, 10, 3.2494745411942603, 3.0299986551981326, 0, 3300, 4, 4.500000000000001, 10, 0]
  - [34, 10, 2.465219654297732, 2.7647007966380563, 0, 3400, 4, 4.200000000000001, 10, 0]
  - [35, 10, 2.8000392845868576, 2.966757557477882, 0, 3500, 5, 4.200000000000001, 10, 0]
  - [36, 10, 2.427790398936093, 2.5703566651349035, 0, 3600, 5, 4.200000000000001, 10, 0]
  - [37, 10, 2.3033011015281737, 2.7349870501740132, 0, 3700, 6, 4.500000000000001, 10, 0]
  - [38, 10, 2.8511354834378206, 3.0348886766853385, 0, 3800, 5, 4.500000000000001, 10.01, 0.01]
  - [39, 10, 2.26868512548868, 2.6692626102216326, 0, 3900, 7, 4.800000000000001, 10, 0]
  - [40, 10, 2.312027819003149, 2.7002095961585906, 0, 4000, 6, 5.1000000000000005, 10, 0]
  - [41, 10, 2.230642741686196, 2.6904273532005227, 0, 4100, 4, 4.800000000000001, 10, 0]
  - [42, 10, 3.053651765728701, 3.206279128377938, 0, 4200, 3, 4.500000000000001, 10, 0]
  - [43, 10, 2.773259098292794, 3.3539261226911203, 0, 4300, 4, 4.200000000000001, 10.01, 0.01]
  - [44, 10, 2.1847989720007543, 2.8937664122503692, 0, 4400, 5, 4.200000000000001, 10, 0]
  - [45, 10, 2.254216724638868, 2.9714859662426103, 0, 4500, 3, 3.9000000000000012, 10, 0]
  - [46, 10, 2.5800875515538393, 3.216186406971288, 0, 4600, 7, 4.200000000000001, 10, 0]
  - [47, 10, 2.63857221881119, 3.2304285702657896, 0, 4700, 8, 4.500000000000001, 10, 0]
  - [48, 10, 3.2995742870094373, 3.175266942202524, 0, 4800, 6, 4.800000000000001, 10, 0]
  - [49, 10, 2.672368119800953, 3.210443037671198, 0, 4900, 4, 4.500000000000001, 10, 0]
  - [50, 10, 2.2417064660578827, 2.9591830408098594, 0, 5000, 4, 4.200000000000001, 10, 0]
  - [51, 10, 2.5232357385056297, 3.006699158048913, 0, 5100, 2, 3.9000000000000012, 10, 0]
  - [52, 10, 2.181653918919952, 3.060697094538527, 0, 5200, 3, 3.6000000000000014, 10, 0]
  - [53, 10, 2.7979116823468364, 2.941992800770543, 0, 5300, 5, 3.6000000000000014, 10, 0]
  - [54, 10, 2.899535262339192, 3.2636411547412556, 0, 5400, 4, 3.3000000000000016, 10, 0]
  - [55, 10, 2.260331698025935, 2.9097037638441234, 0, 5500, 7, 3.6000000000000014, 10, 0]
  - [56, 10, 3.770718415477179, 3.4606609094034457, 0, 5600, 5, 3.6000000000000014, 10, 0]
  - [57, 10, 2.4660892765912856, 3.0045433733602747, 0, 5700, 5, 3.6000000000000014, 10, 0]
  - [58, 10, 2.8569690361109834, 2.804126018069473, 0, 5800, 7, 3.9000000000000012, 10, 0]
  - [59, 10, 2.988499198029702, 2.985102184542819, 0, 5900, 6, 4.200000000000001, 10, 0]
  - [60, 10, 2.796435315921938, 2.832699518110581, 0, 6000, 6, 4.500000000000001, 10.01, 0.01]
  - [61, 10, 2.839387805274469, 3.0850819938036835, 0, 6100, 5, 4.500000000000001, 10, 0]
  - [62, 10, 3.0098898070334066, 2.9563905745896597, 0, 6200, 5, 4.500000000000001, 10, 0]
  - [63, 10, 2.400008707928454, 2.917806809208608, 0, 6300, 5, 4.500000000000001, 10.01, 0.01]
  - [64, 10, 2.942898956484384, 3.070568657570551, 0, 6400, 6, 4.800000000000001, 10, 0]
  - [65, 10, 2.3430295933336316, 2.5079890141265415, 0, 6500, 4, 4.500000000000001, 10, 0]
  - [66, 10, 2.484821118967361, 2.7707974766065617, 0, 6600, 6, 4.800000000000001, 10, 0]
  - [67, 10, 2.7002787638106995, 2.9109711703905883, 0, 6700, 5, 4.800000000000001, 10, 0]
  - [68, 10, 2.5726355888943497, 2.9412876602342086, 0, 6800, 4, 4.500000000000001, 10, 0]
  - [69, 10, 2.8507927714995973, 3.304356968010441, 0, 6900, 5, 4.500000000000001, 10, 0]
  - [70, 10, 2.797301481536144, 3.1307419612351857, 0, 7000, 5, 4.500000000000001, 10, 0]
  - [71, 10, 3.1266177064357463, 3.580001495639449, 0, 7100, 4, 4.200000000000001, 10, 0]
  - [72, 10, 3.367825248315419, 3.552048065102281, 0, 7200, 3, 3.9000000000000012, 10.01, 0.01]
  - [73, 10, 3.0706641082039208, 3.3718530628968906, 0, 7300, 5, 3.9000000000000012, 10.05, 0.04]
  - [74, 10, 2.3473914460791354, 2.9235915836228137, 0, 7400, 4, 3.6000000000000014, 10.17, 0.11]
  - [75, 10, 2.2898492008541154, 3.0157890038694255, 0, 7500, 5, 3.6000000000000014, 10.43, 0.37]
  - [76, 10, 2.569598108127867, 3.1626563335028055, 0, 7600, 6, 3.9000000000000012, 10.65, 0.37]
  - [77, 10, 2.4119586513073217, 2.7922390346744783, 0, 7700, 6, 4.200000000000001, 10.85, 0.53]
  - [78, 10, 2.6957982728641436, 2.8455180998117537, 0, 7800, 4, 3.9000000000000012, 11.04, 0.73]
  - [79, 10, 2.0056959131336702, 2.609386290759637, 0, 7900, 8, 4.200000000000001, 11.29, 0.93]
  - [80, 10, 2.3169731127293454, 2.8848095147290205, 0, 8000, 5, 4.200000000000001, 11.17, 0.95]
  - [81, 10, 1.7260116023952887, 2.471336583645465, 0, 8100, 5, 4.200000000000001, 11.2, 0.92]
  - [82, 10, 1.731348048933027, 2.3121051461878075, 0, 8200, 6, 4.500000000000001, 11.47, 0.95]
  - [83, 10, 2.376583726886161, 2.692622626679813, 0, 8300, 6, 4.800000000000001, 12.14, 1.29]
  - [84, 10, 2.023541619185599, 2.8209008198065146, 0, 8400, 7, 5.1000000000000005, 11.66, 1.09]
  - [85, 10, 1.9844891302955592, 2.6230882227583807, 0, 8500, 7, 5.4, 12.11, 1.29]
  - [86, 10, 2.071183944485505, 2.7286306146534822, 0, 8600, 9, 5.7, 12.3, 1.4]
  - [87, 10, 2.139811382010434, 2.4618254716227383, 0, 8700, 8, 6, 12.3, 1.43]
  - [88, 10, 2.3093731372848603, 2.726116808269499, 0, 8800, 6, 6.3, 12.39, 1.42]
  - [89, 10, 1.933116425975754, 2.5838542444037667, 0, 8900, 7, 6.6, 12.16, 1.38]
  - [90, 10, 1.9768152978416242, 2.5368594033720595, 0, 9000, 5, 6.6, 11.85, 1.19]
  - [91, 10, 2.284815560334919, 2.836997701359752, 0, 9100, 6, 6.8999999999999995, 10.73, 0.47]
  - [92, 10, 1.924739285016455, 2.315824297955747, 0, 9200, 4, 6.6, 11.75, 1.11]
  - [93, 10, 2.4342416216977654, 2.355403410247513, 0, 9300, 4, 6.3, 12.17, 1.29]
  - [94, 10, 2.846567254319354, 2.8734672791492266, 0, 9400, 4, 6, 12.17, 1.32]
  - [95, 10, 2.7887688068683074, 3.050930028185697, 0, 9500, 4, 5.7, 12.33, 1.34]
  - [96, 10, 2.364579621164406, 2.6723956962609803, 0, 9600, 3, 5.4, 11.74, 1]
  - [97, 10, 2.34443141004462, 2.4218579413128225, 0, 9700, 7, 5.7, 11.76, 1]
  - [98, 10, 2.2525931859828563, 2.4561443650225367, 0, 9817, 5, 5.7, 11.47, 1]
  - [99, 10, 1.8858880200993378, 2.289549297442688, 0, 9900, 6, 6, 11.39, 1]
# checksum 1d3f8fa31c2afcfe
