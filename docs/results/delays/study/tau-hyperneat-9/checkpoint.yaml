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

rng: 2050244948010345032 17323840291993825131 17567194585097256554 15126391629847605079 425722712760347668 909628265957455015 1114207177302638164 5931045929192130338 6164393023799137990 17153569302640732918 13841343308065817902 8934565834825676102 17327791888775983044 10021256584599806254 5431342889515289345 4278334917813431514 5743098065674941463 1705825783384414041 18174388453416549943 10059991117497820216 8180027331422822148 313330116706256795 8755397678138267400 2164609102759385939 8209741198769697071 9121790462952000279 6028618257255026572 2880163105056014697 2667364423090118815 11918543092759288385 11793294672371048001 9519386811371238668 5347389218446248397 11917905251354927899 9246991435510414766 568222284917596547 3871980441690146041 8177012802395455223 12645610148747435597 12254523894001876312 15331488960773858457 5876304369000304117 15842194950839618716 518697886070421263 10524646008201694834 11544648576132125852 5351359454920455324 17389167326555386456 14212445185757849927 12536140503784594890 2632060821349275076 15369263657481125165 13653850759428847139 10229290916805775077 9218314357328771972 4753380291859551024 1186510570087005271 2219734818447362851 5715813995618907777 16703694228697446323 8135829699868259665 9443812592310758237 17812415151987082894 1020506922473999593 15463935100223703672 14539099700476637986 16983898011493325807 9744688053711754175 4177193760477159444 10541160441993918582 16727595723866269233 17026356575072765511 323138311630708984 2853744540985451877 15377537451480041280 718972052155781894 8237511780546312216 8619029875891347156 12508516302037404324 15607969341475435303 3986730684658993834 17851277999137249773 1167614682362157214 5338727867803060321 5822616421385152986 10203054285018161341 16353311474419201061 17974257464975295498 13623278178953516440 14951874978694283885 17366201881949716076 16701622622881496367 13103077799761264581 2554605258992755695 14073428629853379878 4322756168766327621 3839374064591321626 4427770503213881611 11362907648693512793 1990759698300425206 8258958845865477855 10369845185409222614 16489049657724344514 14481683787945485895 11859454129992017087 263139781373919025 550384914881025460 3453551991073164957 9065577159453759503 16191047773524615483 11506654437661874822 9159412361757524701 901578813885547158 4854157676313029463 4228447314256516605 8378226860133522478 208028354740279002 7079994884433742232 14767505647644703491 17548461866972926540 6273336489105492357 13161463949444607550 2740970721929211954 11468184837000956531 16595775024194915455 17934653815581860624 822967919007109217 3448342875325454167 8193119923370627341 16511629943612212263 2457207149079420725 3860288677392309704 5028244803860594687 6738497936526562919 10469571952392635176 4577847428774037613 16059230907206761769 16489031506753380038 3476945683332896554 7329416145869134458 983832329118068027 11912385694429721414 7302722414119234013 15095377272895854086 18005087450866638008 17628686733096150437 4996678373586586679 2432809177161654132 12787006367767692928 2466397003490603373 17414379336703070428 28220408572128710 14658081432212603780 2223943269069145840 4806812659034381511 9070874930718834261 1787191716801928594 4430991962260783686 5115466793551997373 18063823883058086444 11631536852294914686 13100336913492023145 13930159092837980664 10662491447852881506 4721059649898638652 7894358028495050866 10216247372628345709 14316421796293645584 10733127347088971513 15539385849673537929 14456083788537982073 7169327842067303608 12217866576351203304 6908444692882859873 13717663181583081250 4509116225204946395 15812395154694423105 8806281150461496034 5595038728612685709 4844547497824098794 17682665720291126357 1664345564738050116 12725190245043828960 1932741131711398522 8293989959216845329 4727200784658620697 5424488580457370525 16698505220392154963 1689997746925682122 17879606971719353329 15771576580557906371 12799246344452258038 13809531945926631246 8664026123715668314 15752957974568836346 12945834094051998922 8187504264517682827 13820905949518070691 16459367002032475253 6047468872227898430 4106404421810916152 13952764862979442525 16802178271367114179 7923969520784576376 17852510064516737485 1836913484678395226 1197376094273335042 16385812011755418301 16061780374733914197 16542716462833652714 17465654196252362673 13250403955685199984 15408624546131693396 302049602552883979 5867735910438045084 12946873631603179709 15914975056548984867 954123276273121923 14035678214210014826 5477397783757391641 8332075717873817400 14386072022990851560 14368362737490368242 1156555995003110712 4327191335812039222 11473667307670123496 2615759125012221677 8044825467726362443 9092335164840384343 13737881067539110543 16900869454671400873 5905890864157778323 2181666549521182130 3746672749214804324 5653484557067142270 5308871695510467390 14311825230255116192 1141960000446408115 10793050993719472922 4172395223849252011 10996962572271990879 17712081011706247919 15359957889717982780 12373126813712066056 2037541483641013882 7390153760526240129 16881429641109427904 12313136907046082728 8468420708495029888 18168255516881988366 5805466660294273585 6411337154453478982 1576971811195778201 1265629164854830409 6318692056916372190 16851364849563828146 17528141785080393366 14250097734139111634 15430075831964054060 11705753180893244320 6865343155347851354 15836235364942344718 6844012830428247743 17656723282634531871 4489810570544759731 1033384361052798320 3002472998308403343 8759946888087340638 6030948847028606934 10050450514337084848 6993866667306974542 16323876231299703359 8633664791170591706 10997293973352169118 478853573476899762 1727314411600624325 5855118098138394886 8882756500815055054 1817641466676806050 3169219322969783751 8548544278822273552 7821146625401109077 2133578942714585377 12929626188455109672 8775774847877204960 7977827320973410486 18234231029815636751 15511573478680714132 10381048955783941451 15127706606074382663 4987256205361495521 6177552668917023446 850043185935854934 12536643297775473257 9659416940394386051 18081578468028010228 6546467442877987864 3426918251789738243 1363657519454822130 17527430949328457965 2963621092891878320 17047252489878220621 9232301056124847448 6308754073463122900 13287305969208103745 8366780359385691808 3465178672816239274 281786344118964198 12947989688770647399 2895346963471903363 2848679195048310942 2626059258485337969 99
next_genome_id: 10100
next_species_id: 166
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 12, 26], [9, 6, 21], [10, 5, 23], [11, 5, 25], [12, 5, 27], [13, 5, 29], [14, 6, 31], [15, 7, 33]]
  splits: [[0, 5, 13], [1, 7, 15], [2, 5, 11], [3, 5, 10], [3, 6, 14], [4, 5, 12], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3325375061038618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5801087581540056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1740048212072054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8192273617864525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1689982448487942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6558508670407206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5499415753670326, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6487626615842818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2035075879203596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0478062956515215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14597325689963836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3547314694753059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07145354992592602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6949569593439164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3136529478004915, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7654551957870619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34558650765745347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04139494292148893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0005931334052187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05579329804277966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.234369364628796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3622839477694216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9472619280198687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.201951350325677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47974978696182685, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9688400973614817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2615329064348991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6682177627918621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4667348267642024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8759397128486555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6290580587178699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7287202958360306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7061042333397094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8771050987876441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7062176243423486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.047987388166613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.448599111284771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0611948360546704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.865383618940759, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5236581348344354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4696456144653204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.124046312731307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8283065676094693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4679285674549307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5221735918631185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2429946673292924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.840395495186706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.964881282719866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29739960629052486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9709003666271059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3019821486749435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07145354992592602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47974978696182685, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2147383468018975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14797835987545288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3528508929537598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6469862692469142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1693662099145568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5423897299955958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5978613849489158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8693435207821385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.242854637670934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.868006220828785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8716695378649354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8401919703489766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9120019448373968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14579129836177618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4667348267642024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8759397128486555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5978613849489158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6579337831193575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7061042333397094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.242854637670934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33118078185743316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3063708733333959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9120019448373968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9981432911380723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4152139087655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12170499085078273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8293517496320691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7235381019358584, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3847594973781465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1597404638207687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2940702065646935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.35139201007455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02315764381927239, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5035159831080673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8346264184961418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5926297049045384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14989903168023427, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0562580216187842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2008576736551912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6494336107220984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2239428503975296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.063318587524409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07145354992592602, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1066091469390904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7059704693457818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33603912086221654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17641928467240875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7023882915052986, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02934540959182802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1729713960330668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6370648291893617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8759397128486555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5978613849489158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7061042333397094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0261635414001653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.242854637670934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8976453191203395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3063708733333959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.009776446422757767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.825487076503042, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2747080569353444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485968085985722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5590513960248047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.668527702058913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7201871707878944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0614044469925945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31150400834184216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11082082355574412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4360843216596355, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10939922479145398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5656153332021132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5450189004607355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2212040000243365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239331386896414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2138115380267463, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5132190876796751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.084579903021064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5537401507676861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2166693360013183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5978613849489158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.897703015621631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8623925667553289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.242854637670934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3063708733333959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7960603288276167, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7725505365987992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5555123491783742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07505870322212677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.482384574674388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4667348267642024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3226491052190446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13424747785201735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35263655987567055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6045513522373476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35424291455901924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3219540434204486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2929044427440408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4200251379720794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.214582347889412, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.795728981253072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1732393233632146, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0307775510048878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0645053733859964, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3465614202367765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1186217696938765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0906449445473132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5996511953145489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.240790912328901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2161582662289803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39742597103217736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7728336257457089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5160761493028416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7873962442775564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.747113737929749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4346660887293918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18509878031610533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9566190920237825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5642661608432118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.516398300965272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3169985293285831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.969807937856386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4847361111949633, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2812784228953912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5727411930043402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.540849336276033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.391536466613504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1104293313296418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4427905969730307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09999049246460062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2690148662808127, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.817902415433507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.061323556600141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.522235327709436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36615812854154056, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1036954741181035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4054275691540252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1698179972905403, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.391392195382397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.926638776731176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35991700187114883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4249500295939255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.018397079482113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.4986683533473935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4005565930646131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5359857350639641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5458733881771122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.722781524990908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5902477896268568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6613838867727693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08042236826312454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5286182521406774, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6984045341423912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0656024758560965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3984270522616762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6119912072757243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0771425407425887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.048049633594243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4620788112440112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.587570303778436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.836841391077435, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8447049430967555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4714780437323274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.406044584922371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7465742880545967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5187265533131603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2450042374078336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.537559383563174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0074370741714345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.396838140127688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6574552870219003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.589280249618774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45162233026427523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.030461928444813546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4912406134091367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.008700376002514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5231942379822945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4669869245715228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.229410208960304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.1179422276142805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4914845542081739, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5704023159700746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1139725376376286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.963195010400899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0989691752338695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6132823735974051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2455923182254739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.299003406021791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0889242341213698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2632559647537391, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46335671123831856, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.938789121385405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.257812546167708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7796087945093814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6493856449905373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9780410373393267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43300939478401945, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6848654993649554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6787484510133708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19843857132573806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4213074564571697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38059661564570973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7445044671785359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0891973586685064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24312481391160445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5670049731988309, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2683183889503122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3409027349559879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7252299014206754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.329348760886942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3123132001218916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6114376232015606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.3002080816844925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10525511546626054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.060290811622978, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1082004667273726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.8541225475788945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7446751264618325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24001837450889363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.048395505584094556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.517607900849558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.665513435810322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8272199428004179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6650986104032726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.0713361511609625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1067140838416627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5103186558867348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19876692325823675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15515198322571344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.767828490793892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1368005566745467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3000250246979874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7171368916818035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37753806984877625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5078666783017791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4476046450151516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.0135573084536014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1444596328258605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.055010590078286, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.909555550880289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0169176602858871, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.254846101746024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.036282239229776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06257920199838429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.433865987850076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2951382751672518, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5923275405827539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8355635747724284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2195376000245441, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7119923712389666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.513024852220843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1006875596931307, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3500262174326856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5780870231273652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.921187010932106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0448968034847389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28872943320138766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.172433389793776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6851244488312778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36373054828774865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3450440724726818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1063749497238957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25720168498332385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24621184887616543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4382170911060834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5994844892258149, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.689830481138262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5594013149043389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14564045842959222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27279476912837375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2085958689591747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19946723345130019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.717741285309123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.598814592219649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6557142312662003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.512968488791475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3484986938590638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7835429109547081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4452933332416023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4228533544031314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -6.026250259253208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0646149880524591, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22064129724445075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2344943445649967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21776629380841406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8703031432641952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6143588882037483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.66951132235689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4895861499621137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.780269139877543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.327707568336884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7513338942992984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07274311818339999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9499273155520844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24139116114934328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2299727891562378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5329217507474697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3538332394433189, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7043361248701145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3729178407522826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0886831072257503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22353196854912732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5016449973852721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0237728821690726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6714503387994295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -5.793938162839848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3458472670552166, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7071353206269415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7615070288856782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.200895327587097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4816036012313993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.146695826618568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3696549093496593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1528646171446573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.480871594914976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6575099493133056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1459190740043566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29898238483404155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5725883409294948, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.872855486155255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5240490497250683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4488581183385545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07579026266583172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07941740406577633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6374994690549476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.444149729336786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4464168469090022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5577991965458449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7684837475847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8448351516191992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.872855486155255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3354847468161828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11092029495467637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7508590987139505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4126571349831249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6374994690549476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.444149729336786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5299933199651696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7684837475847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44241966223785034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8072840467605404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12651415716788625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.1526424940116557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0971990119222554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9299257900352662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4427015734275803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2201680530087013, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8621097757256015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1202356635483106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.195206843485647, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8948413821683002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2652171733558344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7111312987896468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11645861523290024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09586698196703969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.080712992755535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15510089158945306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5672322407745556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3944196028122335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6386533890357444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5784539805991518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.718020997999436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.146695826618568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5896328242384268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1528646171446573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7305570099063994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399553263350527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6575099493133056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44742958356578566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5621228253646143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.877917148875697, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.872855486155255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6212589217547317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3423649897482347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20188654238552206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.444149729336786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1826596875842776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6068128238295245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7258204469990188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.125697820951098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.489973898109272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0726858105423283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2396447384958114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9592058288271936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09586698196703969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0828550683134974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4199476379692895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.131110934366233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7396863261298314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3256241430448163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.650670689351304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7684837475847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7936287010361474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2278605344698181, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.003007301862436973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7640674324721062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0905959470723918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9774793538443367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9971144162949188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3594456790461815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4333012081000358, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.605217186118885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7175352801292494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0936204792000654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.541327642863309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5567834981863333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1106792326908089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.08315580842882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0361543995155331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3868691392664962, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6829664632161465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7840718368130353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.146695826618568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7897345530804727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9493530696925225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4671326115682352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5030368163946162, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6872761389883477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3983384241135566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9915629583272941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.820483440917629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3647301203988531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2099919263677551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09586698196703969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14371686154353272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1483798272836676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4142042950967877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12559702980969845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0361543995155331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6761189643899033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9924550654410406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8451140143267548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3256241430448163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2170574950422524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9949564406732648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.449252631602345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6120076509831627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.967236748206851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3288792580155806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5277331020702007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7678979975514484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2348368227542528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14750482907574702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5451565525303217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1202356635483106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9047206746550045, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9310879437152372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1339547235442809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.422506503091403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3910708170300701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.380903978879916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1325333351034965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5576427713454425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20115175824289144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8769410240590326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1095042970183493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4565115833649074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.643431931261474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5611799149825805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.983536414246622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9310879437152372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2829264229506146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19531222789830305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.422506503091403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3910708170300701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9829292478816183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2692765319438009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7120232661578187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21405418490606565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22552752770506435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9795514311055231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233874089122087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.810043453306599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0675353248700663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4451826834534036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8544311392184714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9325278508090955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.4796142743613716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.03243768761436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0709706780562362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44017348585087035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5368730836452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.187817127722744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9248283219488571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9310879437152372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9551127811054385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9450068324316552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1339547235442809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7411400726334361, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0377924541647876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20313314978322777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3910708170300701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.018981148912813328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9310879437152372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2691447359177231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5417040482908316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5081797034346058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3472137466118483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0269582762744385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.422506503091403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1715540258403121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3910708170300701, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3589922350410468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2889739995327265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5504460837119765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4440545930696804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9177900019637077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4235822307977214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6345946674766346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9714837229806488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6030912386694026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0814121918971353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7259602707790278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1341054205806167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0160150474512124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.227813129981626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03288840295323303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17932066889113263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.331685111805891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.376174422884573, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9591784899757552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5042225074205577, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.027606100958861957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7566794997953643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7172043550314282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0334974784243394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8894684402815574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7928184710451193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0162941159769492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.6410359972281765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.100446308529529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17881830095210993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5515777075029198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.313026481035646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34895535083478973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.814805567721756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5218515486119808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9172183651864843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6477081675158163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7196276238428754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8678479884901014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6283057415104598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0386181043066363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1852210448705518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0052455017898567, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8582260085371938, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.769705659404183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1104822481653844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6866586803595154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1661408461025577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7336972479789416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3267464496535055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0638813990339835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8329532092830094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.941899765175151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5329975854802487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3420914907955335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3611234378907802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4642507156454643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0424522483600027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.016298754091239986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3509041890975233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24619104237738673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.430388566638043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0630296075391104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6830169398317798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6767180891201185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8940920412153768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.763256253711116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6215402553297585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.242836579539806, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8107355708102477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7799896719568475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4293101830925348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8709932712385662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9208404463312233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24619104237738673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2632610193243708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6670716016993274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.85345935470302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.608138968040838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8002037176485782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6261377737390668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6964833630592672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29981389269252645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5855569583006355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9124092552748153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0130571735899334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.578762187672553, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5329975854802487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.370383346976358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4192895609084544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3366153307698263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3583976465609035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.430388566638043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3854429882347197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9826995737911095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0638813990339835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.763256253711116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6215402553297585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.242836579539806, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.834588568736914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483227203567641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18961388962481657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7182894170231078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8489503430612153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045292049589975354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24619104237738673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.03138753467713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3810086142167983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.693800198379231, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8315197371256214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1980420648387218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4192895609084544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7164182639985257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0424522483600027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5831304429613487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21661874104877368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2239378776959318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5113618356407413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.430388566638043, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26334038528520787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8940920412153768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.767517135875925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0401813475343582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -5.242836579539806, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.370383346976358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11068051742303553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6866586803595154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3793693738674193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6878556885910379, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3267464496535055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8118986136726054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8329532092830094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.207768077860256, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.08754466172796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.719270269037061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4601374051828092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.87585883349702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.38899883170564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5017177722427848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.18500589859259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.097882741173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46458497217815065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7412357808527223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.808256685845947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6706291164639567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06004764768822923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8579467976393129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.621157953295581, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03826031944654542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33291122235334747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06804743762819546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16523703428549913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5633024100069943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1044260933891374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702695412363669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20412197452601344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7149871719301355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29086783493684687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.757806282214595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05039326578381624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.299976898448567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013518966970650359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9917552572685013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3235469880766819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42977072886335976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.771581999459433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29086783493684687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.757806282214595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0486097276823778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5709862447373655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18919935448311587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6161169761980874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4765004199325227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16225655481887835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33348374408600634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42977072886335976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5815524467938995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4970917759205853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0614887757501803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.757806282214595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05039326578381624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.372570961436386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3235469880766819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42977072886335976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.338813441288538, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7908886667790982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7126618789877106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.757806282214595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6616491127231536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37355977833464005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25427483909769355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7757949106165438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5922915774109027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8274052196942143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7178837887010423, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4618692908579387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8617946599192003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08758949186215216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4597452323988476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1104968582960093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9685588859438523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06804743762819546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4248782585641778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.854425252984327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9702695412363669, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5889102837526748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5922915774109027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7178288011796612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4743511891604497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.130415787387317, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.375942778080275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9094534767717561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.267897122966218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3359897247659431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.743721906944667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.908519406671889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03827742186047711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5633024100069943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0111386939064473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.255491737104184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10785555520122686, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32680569892166367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.06963268242091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.922936420412353, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8617946599192003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24324804795408173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.90355899341433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0831215729227908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3150377298297149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.127538557532385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3235469880766819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42977072886335976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6471541789625412, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7778977177061086, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3484073182340271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20937791539090428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29086783493684687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4743511891604497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
species:
  - id: 53
    best_fitness: 10
    last_improved: 38
    created: 37
    members: [10000, 10002, 10003, 10005, 10009, 10010, 10011, 10013, 10015, 10016, 10017, 10018]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7281944978413222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8549492231124245, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.13021521185623813, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.14579129836177618, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6729838907487724, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4386916643988228, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2303920801989436, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5459792410607753, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7483692661962151, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2985328454356726, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4002000673883537, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6569746629322588, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18491781165201493, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7577723229059803, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6641556013738943, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.24830004963333013, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8538383230960748, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0536947588337726, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.48790014718068586, enabled: true}
  - id: 111
    best_fitness: 8.112269525668244
    last_improved: 94
    created: 65
    members: [10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1307400759921948, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3049352311493987, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7905552611045615, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2509914563883583, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8688836454161541, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7879914538555368, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.45622752260761323, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5447548069694057, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.28144215332355876, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.399973716410436, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.910826108203084, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.08185671860536231, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2308679457581937, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.7139119024097558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.05262519937257, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2902146826917338, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7191072540184235, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.171154159688662, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.162438823798783, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.0828036553600261, enabled: true}
  - id: 133
    best_fitness: 10
    last_improved: 86
    created: 78
    members: [10052, 10054, 10055, 10056, 10058, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9654503390555267, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6450156330487576, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3983384241135566, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.471058557167285, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.735078802296835, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3256241430448163, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21399261930478003, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.0947297666957253, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.872581823175189, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5028112210862414, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.27907722610745944, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8134750257503565, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6326228083230836, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.299136424708532, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16777419029909285, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.299978216232973, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0362816825552468, enabled: true}
  - id: 147
    best_fitness: 10
    last_improved: 86
    created: 84
    members: [10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.436399295974714, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.18068227907478127, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.828366428981255, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7358429761954186, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8349162636359082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9155243626936406, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3719349820529927, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.830166320281683, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1564610079426509, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.25166278596001557, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.830862655595679, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8786361511115268, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9308066567236395, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4518041408370645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5496299769388098, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.09820269764601378, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.31607233727572337, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3821215010757446, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4486859627676574, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9354694385199718, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.193335247800621, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5448807143606316, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.679783151927174, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8632816318447694, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6168464038960526, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.208133927692792, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9472591984244413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.15984882313181564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.2217632720001665, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.01139162377137587, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5186187551543, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3535202734209607, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6568412849607381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.636715057812312, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.866973967664245, enabled: true}
  - id: 161
    best_fitness: 5.806547805165909
    last_improved: 98
    created: 98
    members: [10097]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.056129969929393, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0357875330413924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.903264931222826, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.02208929505923196, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7510213996738964, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9530575962894465, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.80206929273631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.22102988021229675, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21789904173829397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1048736219201092, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.784156286699858, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.29683080856981814, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.3529527123954557, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5927143324940999, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8106823706439568, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1528607444097871, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.789700878076654, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2512911824146795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.544757985913777, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.335917991011347, enabled: true}
  - id: 163
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10004, 10006, 10007, 10008, 10012, 10014]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.111450040227719, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4375545897438046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.697489550454981, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7259880467201297, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3325375061038618, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6492511665255964, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5801087581540056, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1740048212072054, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.8192273617864525, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1689982448487942, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4086078198862864, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26533073883946046, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.0178079577045565, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0050443244165999, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8903049300311672, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.547456050612593, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.08119539042714577, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6558508670407206, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5123439509526104, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5499415753670326, enabled: true}
  - id: 164
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10053, 10059]
    representative:
      id: 10053
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1657754240711116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.200895327587097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2975205590412884, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4816036012313993, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.146695826618568, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7092287972489586, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.3696549093496593, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.53533381578941, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1528646171446573, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6450948172782343, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19911678397904975, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.480871594914976, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7255100129715868, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6575099493133056, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1459190740043566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7784591903756282, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.29898238483404155, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5725883409294948, enabled: true}
  - id: 165
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10057]
    representative:
      id: 10057
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0348335547405183, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2837726108824047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9299257900352662, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8617363667068303, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.961977724003182, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0944954723096083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1888460519136705, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8899234054936396, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9704301198562316, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2579965346208506, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4427015734275803, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7527798660120314, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2201680530087013, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8621097757256015, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22108467366081774, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9841734100297725, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.8964784997849806, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1202356635483106, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5695894160599918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.195206843485647, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 631
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3906024473388059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7195197412703807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0476570220647674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6557559245591342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0249206684429093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47525347326741296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8005219947092221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6700080726258731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1197277625810798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1669774656378089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19038467348724164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11002453765297693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4133916710904802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1662860359567642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3925138533319745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20115838063223168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20073626538422285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46638655300255344, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5741468662017122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6226132323275961, enabled: true}
history:
  - [0, 0.2865833921127156, 0.006350332042128485, 0.03539041786347778, 0, 16, 3, 6, 20, 0]
  - [1, 0.3154927165316759, 0.012885200100962528, 0.05469161136105431, 0, 121, 5, 6, 20, 0]
  - [2, 0.9567924234157552, 0.021917999322451552, 0.1116615915760719, 0, 222, 6, 6, 20.01, 0.01]
  - [3, 2.4297232739330643, 0.14895156759141548, 0.3477311433955727, 0, 362, 6, 6, 20, 0]
  - [4, 6.729166829765473, 0.21680258466441946, 0.7625655700484307, 0, 438, 6, 6, 20, 0]
  - [5, 9.2477107170793, 0.564591417631926, 1.485086651105053, 0, 557, 5, 6, 20, 0]
  - [6, 10, 0.5591920558559648, 1.7341026053779234, 0, 631, 4, 6, 20, 0]
  - [7, 10, 0.4753784416784212, 1.7387727498518568, 0, 700, 3, 6, 20, 0]
  - [8, 10, 0.4313074978561602, 1.5855951786978686, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.5664273803959734, 1.7931894039022294, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.5504896189481399, 1.6832344459163853, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 0.7110165452197938, 1.7852337780965508, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 0.7726415318548149, 1.8608051337501306, 0, 1200, 8, 6, 20, 0]
  - [13, 10, 0.9690538559471871, 2.009739377797225, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 0.6375924528778046, 1.7116145358707662, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 0.34427091983685465, 1.3640091496378344, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.5967299316204364, 1.6747394894949565, 0, 1616, 4, 6, 20, 0]
  - [17, 10, 0.6688356899081979, 1.8989564529986562, 0, 1794, 4, 6, 20, 0]
  - [18, 10, 0.8312164816418636, 2.1670189422859374, 0, 1822, 3, 6, 20, 0]
  - [19, 10, 0.8960302316670107, 2.108453793249464, 0, 1967, 3, 6, 20, 0]
  - [20, 10, 0.7835115631864304, 1.955628802851469, 0, 2081, 4, 6, 20, 0]
  - [21, 10, 0.6228312055458338, 1.7610509969490782, 0, 2170, 4, 6, 20, 0]
  - [22, 10, 0.7792201745695186, 1.9963627819001442, 0, 2255, 5, 6, 20, 0]
  - [23, 10, 0.969580951361706, 2.081965367548541, 0, 2320, 4, 6, 20, 0]
  - [24, 10, 0.8968684516961516, 2.145730850021713, 0, 2450, 3, 6, 20, 0]
  - [25, 10, 0.9900043221681193, 2.224399803653036, 0, 2557, 4, 6, 20, 0]
  - [26, 10, 0.8839963837461212, 1.928870721211592, 0, 2651, 7, 6, 20, 0]
  - [27, 10, 0.8294062703673059, 1.8093177833761946, 0, 2744, 6, 6, 20, 0]
  - [28, 10, 0.804118429492884, 1.8198377705184692, 0, 2837, 5, 6, 20, 0]
  - [29, 10, 0.6256275766956216, 1.7539071740225352, 0, 2946, 4, 6, 20, 0]
  - [30, 10, 0.8161454483641828, 2.299041658837401, 0, 3013, 10, 6, 20, 0]
  - [31, 10, 1.2158638338034067, 2.4132798595374174, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 0.8455877979836322, 1.9966324045944326, 0, 3223, 6, 6, 20, 0]
  - [33, 10, 0.6710280019666109, 1.5903308244297978, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.1025131418158955, 2.026816193950339, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.146484808287214, 2.3304565410617184, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.0710771437394788, 2.163563943657945, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 0.952511691860745, 1.6967576853009074, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.3786415574812745, 2.142663789949252, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.842619893396233, 2.0388439503567515, 0, 3964, 10, 6, 20, 0]
  - [40, 10, 1.3219122124616678, 2.523407625820034, 0, 4072, 10, 6, 20, 0]
  - [41, 10, 1.522728790177108, 2.5586413363747926, 0, 4144, 8, 6, 20, 0]
  - [42, 10, 1.5987255922804897, 2.7063858469833617, 0, 4229, 8, 6, 20, 0]
  - [43, 10, 1.5366921282277268, 2.8981146058023395, 0, 4338, 8, 6, 20, 0]
  - [44, 10, 1.8428265709844565, 2.900391152134829, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 1.3931830371591252, 2.6663212616741596, 0, 4500, 8, 6, 20.01, 0.01]
  - [46, 10, 1.1265036557282462, 2.574727271425502, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 1.3381689555832152, 2.839147984194349, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 1.2670265553318252, 2.7929572732733217, 0, 4847, 12, 6, 20, 0]
  - [49, 10, 1.3609500019683165, 2.724709965134913, 0, 4906, 7, 6, 20, 0]
  - [50, 10, 1.8519439247566938, 3.2864260381860513, 0, 5014, 7, 6, 20.01, 0.01]
  - [51, 10, 1.2277641716617353, 2.5978095679052706, 0, 5113, 7, 6, 20, 0]
  - [52, 10, 1.2104164907771897, 2.588648662344739, 0, 5215, 7, 6, 20, 0]
  - [53, 10, 1.5444828932912262, 2.7167876925247105, 0, 5317, 7, 6, 20, 0]
  - [54, 10, 1.9748200178432795, 3.1207631018807, 0, 5408, 7, 6, 20, 0]
  - [55, 10, 1.9694504324454396, 3.249945385118994, 0, 5515, 9, 6, 20, 0]
  - [56, 10, 2.0817668746643623, 3.1717128929039546, 0, 5606, 11, 6, 20, 0]
  - [57, 10, 1.606541246498374, 3.100730275469291, 0, 5711, 10, 6, 20, 0]
  - [58, 10, 1.3170249619155054, 2.820116971129832, 0, 5809, 12, 6, 20, 0]
  - [59, 10, 1.5912820218843464, 3.034795555249543, 0, 5908, 8, 6, 20, 0]
  - [60, 10, 1.4739368251115872, 3.1023831387391287, 0, 6014, 8, 6, 20.01, 0.01]
  - [61, 10, 1.439635882754521, 3.0702913916501346, 0, 6105, 11, 6, 20.01, 0.01]
  - [62, 10, 1.3418533173518963, 2.9026064594151495, 0, 6212, 9, 6, 20, 0]
  - [63, 10, 1.0720463409754992, 2.369765952697295, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.1919899682195918, 2.5711516731575053, 0, 6400, 9, 6, 20.01, 0.01]
  - [65, 10, 1.1848313427448467, 2.4946689555655723, 0, 6500, 7, 6, 19.99, 0.04]
  - [66, 10, 1.5076849153083582, 2.6174956467663644, 0, 6600, 9, 6, 20, 0.02]
  - [67, 10, 1.2864532482130304, 2.5367201624128337, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 1.7041903709373754, 2.787677260756982, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 1.442780669410839, 2.7893845653515474, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 1.7300634025613086, 3.118625877961581, 0, 7000, 12, 6, 20, 0]
  - [71, 10, 1.9331147590767888, 3.468020673175389, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 2.376665931944113, 3.4785270313142327, 0, 7200, 10, 6, 20, 0]
  - [73, 10, 1.6115954730446829, 3.0462815304592006, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.422866195173589, 2.9128039166432, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.9203175372089967, 3.1431810800014706, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.8976743525257547, 3.1461843668360894, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 1.9595485318534172, 2.9991714189999974, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.7625711545312945, 3.004810888752514, 0, 7800, 11, 6, 20, 0]
  - [79, 10, 1.9783805095093765, 3.265453562041387, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.6508865171210922, 3.097139039234363, 0, 8000, 9, 6, 20, 0]
  - [81, 10, 1.9859668520899065, 3.2575176220534985, 0, 8100, 12, 6, 20, 0]
  - [82, 10, 1.5714471443869493, 2.904190931535953, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7756921964669936, 3.1220488187424382, 0, 8300, 10, 6, 20, 0]
  - [84, 10, 1.9308044221827705, 3.3189537028491967, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.7488598278179779, 2.975272265658808, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 2.032457795140736, 3.031200859101302, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.4001717022394582, 2.8341950374502334, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.8685291665938322, 2.920790474831522, 0, 8800, 8, 6, 20.01, 0.01]
  - [89, 10, 1.5842307366094446, 2.89657231945144, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.978145986725489, 3.2351394769086945, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.739575851744672, 3.075952523135972, 0, 9117, 7, 6, 20, 0]
  - [92, 10, 1.7733299655644128, 3.095097573648691, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 1.6748609098609715, 3.062414377598288, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 2.0916247143029936, 3.09954414553813, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.7701120054579915, 3.1376435794991084, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.5178985031440564, 2.7470488967239755, 0, 9600, 5, 6, 20, 0]
  - [97, 10, 1.016959208924271, 2.332736212650524, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 1.4586784699113389, 2.658402275737784, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.2861832150397177, 2.461736160115505, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 e56f57984bf9200b
