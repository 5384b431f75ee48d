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

rng: 4334042070926511013 7447798621494508301 14077033724059448700 2439044729750989284 17232717570918662926 18164394164618923586 15697946812727561483 7737034786955114279 3172729750117010620 16316391715815657612 3794099571182318413 10518104257291976278 15931449530261064494 4091641866797454326 7810879470600226444 4790700443818874416 14481548845818732616 15435644445107766109 3023693855765525551 4048887211588765839 17770655778702526662 15114554827652937068 5782734822563205841 3397489818180353319 18038596731681779226 12891534501647046985 6139769350214454296 12953226048830601885 2189207365713135465 7405944264237723144 6745341978210228322 12881952438780529511 4185341745903881862 4266751048921029998 14579781117342143311 12366094735863453013 7950985023705817034 14151662434783390533 15238094563102274671 17638058987983101433 9783337626875361886 8149430065329639189 14130435655137323592 6419390024381463243 9944202648314064544 15476131681498845940 5732010857485000484 14606825971848853422 7655097874264798223 3648141056475133525 5624704110906780967 11002599025212617129 4259695767373306471 12871761047758897997 4983088821068604684 12991018839222481626 16081409411217400763 8301336221553889746 7058185561034339539 5236165257463793187 5482075761641226205 7214497711708687444 7022451508424424658 12738948937596662865 14261784686425175406 12788272429525565673 17681110052870397030 12300840655425845807 15043430104646911337 4983531765669393527 16373849653673960445 11158895111463944452 5686072080671543144 15120144983352975375 11621098093840478874 14312009962209956460 9727336777314304763 14774215125696945604 16764674220520407183 1152572414408602905 1140021523750040164 16775726038742594451 11193988843900498943 15975773857287260826 15400909733015334191 17716474951531701448 7151714890241736953 11991676708396778753 12511976432113410208 12006336153848653929 1220634913062638217 3091400522484659315 1678781072718001886 4328800670083202611 5018949390165561670 9003634967907967016 4832017824687877724 2967535633125874313 16908563545309067177 2044647114487152081 15241907943400368047 4570818908488134005 8162298656699816842 17640708439653505836 11432214383983186329 11040582502119229687 17073462478457415242 15380048204015037456 437214321461418071 5953311607173355091 1372963375446701025 12470155407946684800 16215388914607774865 6306809332782799420 12528899718703026271 8256073653226637110 13749584908509697315 2013996635192809706 451116691169553109 16630710926243762394 9834765981812014305 8082450021146579570 7310954310270291534 5443345726187566883 15742908267402921807 9245267603988055410 3141734930160249383 13069902066188791726 14044385906421631384 11245436340431612858 6632398249629066873 6489556398688439744 13786943898741822865 249207283947620135 14837683866022082766 13370154333813048474 6961073277633336267 7850354089015116057 13239331792481665147 18364794843958064552 12562917396680267231 10804711373828313741 1460798609780070715 11308634302240732541 6377072906787691077 11193666088835553153 9730003061862279948 6324644326577499023 12601819205918674887 9909330840455200900 698834172795789356 18430298513307407793 7621636869782709293 10740902659760574101 10320504008705530755 9766826098188357207 7003619147269144954 3088469258971858256 11974352605072332531 1137052943852350362 4564633561962949617 15709749373670335163 14355125208384376391 16543658755689871813 4555907595042924670 8479130765781559837 16974433784912001131 2960399579574746242 10812509300662593362 2140699059909786648 13830979671643340390 9417790844793386271 18143220145602157178 3038927032367872358 17002597074244448098 6363231503545164347 6588348672683469096 14097408742800516050 9323394778099626718 17843837959054687587 17915298057247290827 17537820311929798784 18168143715413901445 18400969829582108455 17860834584743108916 13343631401429429791 6343074732807773907 16961696974622941009 6207737118630555188 2378587239521690411 9910712728975498523 707273734268407116 15301243615212342827 9432540695396716076 14545634978228769816 17923235542976376328 4246496248979588119 16886474319948714236 3499266712118995590 1482208303042898349 6110900804648363937 2712465121065627021 9264359770814845188 12391469908782726222 3129265618112826828 15320643359814051459 12612680372791597671 17419571562596095845 11582671106868571851 15470632505674595457 12573614347209716898 510176467796297379 16071612135505881900 7812998837836022861 8358798122074178363 2033673931521250936 10261624764282810772 5852520924516817001 14062377480951140611 8368196063600498559 15000331462133237840 15356639062058657740 13008114721510631925 17494486161118040270 14627318424588046974 1623790512327345437 10537535285487374802 2456681124689667241 8063419242639504052 12611604437867448972 567458992835625526 909635943511054028 11264878405713778185 6145844094340095474 1836294136181502379 13996199718831594703 6426437339468832099 10674155809862595929 12160894050931779725 13899061282505168519 7036318826287138761 7054664012571808233 1569024106531702851 5552511692990509154 1992434945514197496 18292209127668716350 10163804875874360487 8151717514320717717 9288642960050170557 2752314599136156598 13306447024807581580 12326443800464265870 11211205426716841478 8291747060575736289 16585197915769004755 14379257128217584674 13449376989297266423 14305907770780447295 7410877094730419367 11472668715503730875 8989593289189425853 16100572904878965177 14008262093394572162 7954385624738922091 6669024248057582713 12363859285518637382 14016975009032250996 10567980329068381025 2412401208704148937 18180344980480135894 9021991063902066994 13698566895967826921 4099791827117946726 12846813750998008420 436617063665281879 3778000818963028333 8428883557882483199 9085651526898470070 17146929197670834228 9453760115784613763 16872504444647439784 17112229375641936815 11153726793663882998 5499610702554434347 2251760155420512585 13849735739858851533 13480278346751089549 14303130808671126239 14294656866044157274 17101004510218050377 4161896357035790471 17693636466411368197 2735105458632898761 11170935973314901197 7268389620920388848 7625807941175521412 13292337010718487027 10442255730828821758 14149260428069894227 9442268742472283887 5013877804498393793 10348312561847203627 17002311151459210844 509975054597377462 2141834715293326666 6423608372899117590 8192932812954552338 10404779054147714371 6794896671140484252 10302756545938552371 16752143004881979901 8612552176259576428 77
next_genome_id: 10100
next_species_id: 138
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 7, 27], [13, 6, 29]]
  splits: [[0, 7, 11], [2, 5, 9], [2, 6, 13], [2, 7, 12], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7714051860162683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09542322905177902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2405405535283363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26344746285948517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.445192012545855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36895352532390246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3288917646312717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11681855327376889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6524369315469007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3011738927740859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9368810239193088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.891853626294916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004629308856883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3506341433677096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7535488877132618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3553240126935455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3098379453947997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8444523619257164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3457637103879803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7331438047104386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.350362707497864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.091144718557929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.048882784494584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1322573431908186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3266224965608928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40771653078617043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6013138359642908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1794395801106468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0740390174877098, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5647426053893432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6138654905837942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.594549478094704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2405405535283363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5314890009809362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9421736785934371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.319316047686398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9977845256683036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4109599356165057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0459533316562273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.444124398877298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1770704695342407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16835414825226208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8907314118217085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.827998941348945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27019526969084035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07410793339614305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.413087255517581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08010561244869924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4597273222957146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3553240126935455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6823029374890095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7708936980455994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8551329521956452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5044215770957213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.338423700016391, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7865747760585275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8947441387269957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2001476074764113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.246196154945543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6405532784297191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.727056609922236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5703078495723741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3288917646312717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0994121153202745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3333631634601983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6524369315469007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6323970697028213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9395667577121414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558471792788208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7865747760585275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2405405535283363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6448835267394184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7307123695223283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7066013155362751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0018969750053581258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8350030299465137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3518455542294793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0742423037756645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4958053685836588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4817798637222164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5646286496877186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01704389375954296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.053228398526032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46089020490218713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.160065473768176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.044369604263495385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6651708691982536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7656495895672875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9399823771028468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2883806735018712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6455122049383066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.025429663530283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3457987995010312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.000632874718564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5646286496877186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3220957558787818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.70126014507829, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24833638391247737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.471415103166545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3358852053700767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.604470458473211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4436428420999665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16285281020753234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.471724918339948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5275649647304697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.997651491378026, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6258968286840205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6728478575323042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4817798637222164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5820872492032874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.260045169195896, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7240357262001096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01704389375954296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6347468761456311, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45709217275087577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4947254754825674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4074281194992424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9008526011340994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4311090185277637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.882870266879292, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33377555430414796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3448901616726847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.298060382293446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.528569910586816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5661098498400545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2969613436613217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8404698369056679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5565074946781264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4235756453063786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9171551385783552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1572433232007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.395199723870754, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6579974125927417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19054808177344684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.881616253694173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17221822030835698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12937667383334567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0064269739896181, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5802683968615154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.306093185694603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.464943528383352, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0466528210398576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4399732500697637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1275712822805852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1027880849624632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3644136771795417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5167575110579625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8078705000447717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1417823161006604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.309189165040997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8504130915118914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27551600503256385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22833140072472896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2448872627820053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23654347626775352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37833244444759667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0551120711194524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.618282363214029, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15945227153231123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7241471080997275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29161669680120983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5629582240409883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.122372452715476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5646286496877186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8021115629513362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5338839396895319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.582235908579067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01704389375954296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49478654037295433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5094252793282181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3924474413679965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6243437665744309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1902855570268236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2428868204984755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2819020197487512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.01704389375954296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.342919129114201, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.256494340847972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6025732772679043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.164525687890367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5993907421909828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9258370187691543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07014450700316155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.976597147221164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7724521813802991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7752268223177246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5651447685361788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.113981611332738, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6120767072311706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7440806054926821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.568780220612507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5696506590587975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.913672583262059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0438614056769642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47440589472785216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0869238081271604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2550153252378966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5004383311559362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7664940039471672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5437415417579006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2008572354544258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5646286496877186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2380938282647676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9496055016664884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855051015076408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9329148308029993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38973570341215025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2770653973983161, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.256494340847972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02246880042006713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6656144042771008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07014450700316155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.831860703482884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4897881295364113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6983960265922293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.979802291890417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37537620966926677, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3560023902678642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1060159218478538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5715596707497901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4817798637222164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.223058026490861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1190750230704922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.099259089404991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.411516906552572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.873015735021704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.476526312766821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.38572793070279204, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4817798637222164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.047087250390608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3865066232276657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32497094760760553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725993631757995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.060313769493709896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6573294276216106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2713836902025315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40372455444536925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2985835874273021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32346677549254865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9150412001034025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07014450700316155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1728034000395233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.18273703130626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.63408171662671, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7783842307667097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5374358843399039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8611954005835638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6046008850068565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24766288520529314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20665083580194876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1861994419268158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.442941294173438, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.367920013282222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9889210384892502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7767684930983941, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9209777724475949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.56760941665723, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4759487414736872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2293209371342042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4365139680229466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6860829547564773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04358913620650051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7860378614034749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7880967156885903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7891158564578717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49791527919755585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0327397584523217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6210464621300256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4475051279371276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5605282813062282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12227047648263159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8850076438571908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27463931644280437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11660405869006812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0341384304351044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11654617587099235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5867120843940935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4708313093764601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9581416639875338, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2241277034243883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8429555846660791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7582817572794613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8472678557192208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1789510729753765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.436624976217184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49791527919755585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.842817146723174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49596149687800917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5637880711832746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.06172892276766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9266768680037468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7008781198636999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8850076438571908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5152855525111341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5675560764440748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1969499628484137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1330191313917988, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4921270282304828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0547586446224104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7880967156885903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43545672040281386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3006365460783338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9432723235273952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8925618713599183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.27697361977593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6604942319051471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07063250402993904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7270476646452212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8806521192939571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.8206710148260594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14305502323488212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3227892673389208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5882571411156408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9432723235273952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.041128807775891, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04192906023562107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.471061796860045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8859142425590445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.978940436976667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2888098106599615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0718049412132444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3924967635585265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22306137960718916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02247175348903363, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2293209371342042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478611728870872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6860829547564773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39827054862353295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7558067193973947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7189473747074526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48425529482283725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33366228792830704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9432723235273952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2788815754482592, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2293209371342042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9766804761016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2547648514422645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6204129277203561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.08929079282658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3083062442335238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2260775452604578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6979677338308397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0683276183739803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6061702023789657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5154659854252874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2478611728870872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.274942529834776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3768329791051539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7880967156885903, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.677542215494706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.021536376276562158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5897047435308007, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49791527919755585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19021770733587212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.034227696859201, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8358494129965952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2980056607904937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4880201704228444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0101057994429454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22936395497388568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0695420481485944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7045164822603713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05374612564849224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3631904458487072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2888098106599615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8437667873682966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3253470774040583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4976625368424175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9581416639875338, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6445147692715805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9102840809527541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5730561870219697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9278876897070862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7286302606783748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4080581744796143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.504699400192253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.675322186024747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9610570974265141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.333730877436351, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.530361423894488, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1789510729753765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5680467480568097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2746917314595745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09237443945571058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49791527919755585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.055030155779386414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9432723235273952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1211541466386192, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0915180258358538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8497628659631757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1619970672342742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8529139030040445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9662853470979509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30907900145995104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.719877146070533, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.45492895122218246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0818667378139937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8927750650938542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5178327385145816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8309380134085562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5570570464215645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0615427340966353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3443939386450476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3781096169621234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.234389885664071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09123131854692845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9024655418082834, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012360360045032229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1583149508513607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.874419913737125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.164202110179248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6699677994841235, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.76513910143458, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.403795977038022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.990041222609611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0915180258358538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9636958143472589, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8497628659631757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3331026672554485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4587907892256076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0915180258358538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3633624357967884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.09590796319546, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0818667378139937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09964440386048323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3651797128087253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0745192989246437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.315244130154115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0818667378139937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3434430736347287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12563929391440576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0144237108780927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8905595013215215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9748826147438128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3063738272486102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3443939386450476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.9750756799967792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0818667378139937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8927750650938542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14796806653263883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.47568797527626794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.778124487182383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.440538439065938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2784356845971505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5799435467844374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30276198616053707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3443939386450476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04779932657048283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2303600152061627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7201412856968061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8927750650938542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9741719458386368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7528005828135017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6626979193451227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9211703860540237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.619859128146881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13093106441916502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3487158394060046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.054039161558812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7121810935364301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.824806551329546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4498009825693812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35750034797079755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7987740126096574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22651657003498052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32710354847664475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3807910582029659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12450273717688154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.710973242957644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9425095829711303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9959385682548181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2763346251489449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2068415884646284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.456117966043858, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2178744900683762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22229828007212138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4909519099063606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5399158982741601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32710354847664475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6322417195220553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3807910582029659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.130024932324749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12450273717688154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.935570722642984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9425095829711303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.061057523415160464, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2763346251489449, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.528977246886813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.54172196274515, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.300329902560402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8400232223027229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24816522355040835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07732635790482179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.836699325802127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7027591726482978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8228311133274437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.508134766958769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.32716862789301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2855584033188618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08287754867105634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02460929913583021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3061137474035508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.678007891737437, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23750609931554711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7363416920479875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23903323677355698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0745323979186494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3807910582029659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24851036076853172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.178000985355013, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.710973242957644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7309468375221942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9959385682548181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02460929913583021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2068415884646284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5222567645674197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19227265897399198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.963313865924494, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30446733896472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.604567013162841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7987740126096574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12519665555443965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3746304790571613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8228311133274437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24851036076853172, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.202798352229202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.710973242957644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9425095829711303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6070500358474007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3754071819138763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49307913198861725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49276939522983654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0873645569160812, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0918199690313426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2998743791059475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.10175307231187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6357861535637551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.505512195800121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2904585428555959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.632083245592861, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2763024809486586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.581257905952905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9995667659157783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192688287685183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5359638799141984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6429132207073742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41507656295480944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2658913732737491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1209513237902118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48544247038082045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.965302783971548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2190198953789038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2874067530573652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7687467969463023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9644007846693714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.586064437147505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9059729816108621, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13123953784465203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44257978834390177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.719065697045699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6181279445047988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907852673402602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6283228048884058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31881038742087975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24284565947796144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.595266465465095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6105726628314505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.080750343779694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9283970265310504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.375009484874132, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.449545133566988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07131057618326339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.071021366896819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8290077180510866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6291220420255945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6786019963069687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5010694476212358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6211580649621471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6949651008533393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3483744733095606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6644944297368434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7332882993367763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.154213216527362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.080750343779694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7207162965733491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6440223829909015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6662648527310846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.223209761353084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3960868190757689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7723126855667155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1620178463298907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9461989614463561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7207162965733491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.594415807910825, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4547799008743303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4630789156756214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4181344669744955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2904585428555959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9894846757542304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 5.044336435327259, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5343318304641735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40865420433779576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.003666036151315, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.000622454211733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192688287685183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24294780114443493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7538215076265924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0085673899524776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29148973511744336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3976834057087534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2339920256355268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.581257905952905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43193915906151775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1071133795895673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4362868386075083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0410834683512693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.036431278621936736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8332436135596345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3225398891569341, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192688287685183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2911856956590477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1271514982695578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2910178188329597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7561711212913016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948059800943568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.137765586042511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8646140263645075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.660685002822511, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2126820989693212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9665340240973908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6520646679698325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2427612301386093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7839407161616735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2936144560141247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4929237942448648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12797864531853076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9396085964225276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6105726628314505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.080750343779694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5659718108293325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.251303548575839, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3640847925145978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.192688287685183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24294780114443493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8905649073060296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.339577958256045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2904585428555959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.32710611321238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5343318304641735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9364643531203205, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.581257905952905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8495618119514863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.903524639524415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6315658407419885, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.753097994553968, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5343318304641735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6152395799917455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.994709706439773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0181898201996777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7698203004987731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.328502346358489, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1913369993211802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2985776929353667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5374881445535675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2226978790323737, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9471792767401757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3776816308825689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.893623110101655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.590938284563358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0638891357502407, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6017408890046041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6451913305778443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0813959973160614, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1994468895094927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8525442526238716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7613288963440226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4734387369622635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.060315641503153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1886407993722834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11126731801460255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6928010088456618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19584111654311337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8044858594243804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09624645542341115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11455484120973379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8744226447826633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7814100004615139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3226960720618433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4168558553424278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6885648036646084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7668869105173883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14590406497051478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.335912927118512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9074161613760474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1714927004933213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7966165908283376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4174628594850147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5938704042740749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4313315019826214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2700344872454203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1883422914855775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14547840508607812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3680142116564258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6728321178232585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.008875360974195952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7623585019784755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40324983925159275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8012127019572182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.165581926637562, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2453659642234614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2790816826349891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9221950416388423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8967296130577087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1054875203442198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0466812499253537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8938944948796365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.490854057090394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7276663007016693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5775451604570805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.992969287681918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4993333349833856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.056384701546812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.900547619998463, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49057703994735213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1101938059855538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.136886308860852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.615842454058651, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7449754499425292, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.834093799056369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5346991103703286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0331217331644735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6300182604457794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.01752301837742931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1219721956720767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1298652206769768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.615407882506299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4121256648800581, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1511703915241316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7299912837513762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5528037428988855, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.497487348131206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2062485222348596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.26653755028649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6409178114431993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.362642166924499, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2641127546182194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2892118699074775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0030014040356037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.319841881963973, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.639434557583775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4133295616104817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47211495166945033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.024173486931151345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1163568552601775, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6522487130275219, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4940455189659771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41416847013481656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6827518185178651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07767492945083898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2662630090275488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1190172225587518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5842356202493186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6469749970292263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5922977386445518, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1942227647337023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.236436240482235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1881734996190266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2630988329875754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.056379554387135704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.840001056268306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27347405220607257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9621827248141379, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.854378505833988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1942227647337023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7942817255459684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.578789934914777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5631613417972655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.430559114130719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.840001056268306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15883307082589782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6230066464373738, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9708998776425213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8046900027949444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5069441632805429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.812033857163267, enabled: true}
species:
  - id: 7
    best_fitness: 10
    last_improved: 14
    created: 1
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8380008091923864, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.6619345345621097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5633462545061029, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6804451276236931, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9120700180623759, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9995263983555833, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4948483354437631, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5727603663242105, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4789182454558294, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.8600214899063516, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8924627567230722, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41693758653654617, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.965923056501787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.05937915770932345, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5532587821845412, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4855746244123758, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.6500843083871657, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7209681134234447, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9050485431568727, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.005863965757242795, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 88
    created: 87
    members: [10009, 10010, 10011, 10012, 10013, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10024, 10025, 10026, 10028, 10029, 10031, 10032, 10033, 10063, 10064, 10068, 10071, 10080, 10081, 10083, 10084, 10086, 10087, 10089, 10090, 10091, 10093, 10094, 10095, 10096]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8030842982357145, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1150393169029249, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25461019626417203, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0989279679026347, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08004007162893384, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.3237449023846426, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5781764169099295, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1225102378983607, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.45902878069371994, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3344774208351862, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.6915091134621987, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 97
    created: 91
    members: [10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047]
    representative:
      id: 9961
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.3907393962004697, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0339337999295366, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.120889702205124, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0995827756960006, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7289771440130903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10316275531249208, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.915723250049761, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7768370667772562, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2822356847940828, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0050804364263628, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8635052553634819, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.100159163197319, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.6165859518523966, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.009524611079307022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.33279279613219476, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6210074637132903, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7506728815585463, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.053023480672533874, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.46019177368174985, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.175219909034028, enabled: true}
  - id: 128
    best_fitness: 8.330499455841995
    last_improved: 93
    created: 93
    members: [10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.32520424445126284, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9459660290597519, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8685632354451245, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07457615902605752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5861146830056247, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.30076350108062544, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.0915180258358538, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1040982659455065, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.408985435448653, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3216292034366608, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6597769654022836, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.176863885349661, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4502977938578416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5868388285861625, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8802852604900084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3829200786536384, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2199742659950208, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8497628659631757, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 133
    best_fitness: 4.526343385197787
    last_improved: 99
    created: 96
    members: [10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.46078874832464634, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.547290906800027, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7021466089145083, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.22928788675963752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9812239157315272, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4162060919691817, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3295398129884749, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3277352795522521, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.669387164652547, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9396858879359324, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.03382977864575998, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.901764392262308, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.71295838636, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2855584033188618, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.174265960704473, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.421368925568266, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.33874046427473214, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9638116822761595, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7519568876321796, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.845494796425699, enabled: true}
  - id: 135
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10014, 10027, 10030, 10065, 10066, 10067, 10069, 10070, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10082, 10098, 10099]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.4938922848843554, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.06916227547481024, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18120263052352814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.10571767139874022, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9606409817324766, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.042547389343885, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.368365160669367, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.714255885569785, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.0345222257995181, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8020846689473407, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46166101378155483, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8323223874627244, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
  - id: 136
    best_fitness: 3.0291362765075065
    last_improved: 99
    created: 99
    members: [10023, 10085, 10088, 10092]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0559200499677648, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.003109096262008615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.26245554862913967, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.173324580470332, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6609118724035767, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8233224701512805, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9496649065313332, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1303018172310635, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.2922788116580346, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8723841883575092, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.298292440195597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.9303673571665643, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 4.092201214584884, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.654642102578613, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.852029828815043, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8743693720804644, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.46559129337125316, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.580560886204099, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5602138903833627, enabled: true}
  - id: 137
    best_fitness: 0.6659345975491943
    last_improved: 99
    created: 99
    members: [10097]
    representative:
      id: 9994
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9105829543973032, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.450647144502993, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41416847013481656, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8922516240489677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4410607397338022, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07767492945083898, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.018067164985952, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.10062235886329124, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.840001056268306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.570183863423294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7205188289141418, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32942707472945254, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.692514948446753, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.3353106045747194, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8793088730030403, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8100522104960519, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1942227647337023, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.5488051154940967, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 227
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0358764767338835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.661100170061602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24010747483407768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07048704511642884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47218291879243324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.657595169549868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4241677959530843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47414085190131655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25173080105335727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6284131223972625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1814491935259257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7371079586738897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8607865888910349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5837169495323407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8698377256350054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9936354271762882, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6779988254753382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04382331378122087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.680280601520378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8759962200221936, enabled: true}
history:
  - [0, 8.190988747508385, 0.08675440610488551, 0.8159311096624072, 0, 87, 4, 6, 20, 0]
  - [1, 8.190988747508385, 0.1831414941266982, 0.8792938789908725, 0, 100, 8, 6, 20, 0]
  - [2, 10, 0.41662776696318815, 1.3922555342970213, 0, 227, 7, 6, 20, 0]
  - [3, 10, 1.4332192947426043, 2.9515024062735606, 0, 320, 5, 6, 20, 0]
  - [4, 10, 1.7619841254692201, 2.7774366121487235, 0, 427, 6, 6, 20, 0]
  - [5, 10, 1.546416060702374, 2.8028657839843456, 0, 500, 5, 6, 20, 0]
  - [6, 10, 2.2704459935420034, 2.828701022192753, 0, 622, 5, 6, 20, 0]
  - [7, 10, 2.559925712859475, 3.2877571806128842, 0, 720, 6, 6, 20, 0]
  - [8, 10, 2.448935026601156, 3.192542802277682, 0, 802, 6, 6, 20, 0]
  - [9, 10, 2.7936435986666823, 3.596396167134478, 0, 900, 6, 6, 20, 0]
  - [10, 10, 2.7356679392624392, 3.591289753555691, 0, 1000, 5, 6, 20, 0]
  - [11, 10, 2.6044552503762217, 3.512864994245933, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 2.455622516581441, 3.343181079146078, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.6874577016113728, 3.322885188242225, 0, 1300, 7, 6, 20.01, 0.01]
  - [14, 10, 2.495591146983872, 3.117553147038906, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 2.604296118377154, 3.4435258860172016, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 2.3088947192984315, 3.545181995242423, 0, 1600, 10, 6, 20, 0]
  - [17, 10, 3.5139283651097886, 4.217354773773498, 0, 1700, 9, 6, 20.01, 0.01]
  - [18, 10, 3.5838675600481413, 4.008961195465603, 0, 1816, 9, 6, 20, 0]
  - [19, 10, 3.0169701545645347, 3.568679189609922, 0, 1920, 9, 6, 20, 0]
  - [20, 10, 2.917022147819623, 3.224485237155197, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 2.712442348791452, 3.3835837714147075, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 3.023442599677975, 3.395539293070719, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 2.8019936961855034, 3.3629810086059124, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 3.6957687502722028, 3.561466346267538, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 3.0760725592688867, 3.530295384347107, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 3.535397998176124, 3.456733571634232, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 3.5649769478215267, 3.658326051568625, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.985453898530679, 3.501909458794369, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 4.456774142735222, 4.084431124821792, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 4.1616546275589315, 3.995802732099397, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 3.8004297221806316, 3.7666629324047083, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 3.934642877242391, 3.8074987773992843, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 3.7034777840457336, 3.8816237860102287, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 3.098436724160398, 3.401142451720212, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 3.9127116196651195, 3.648877271306346, 0, 3500, 4, 6, 20, 0]
  - [36, 10, 3.1516276188524923, 3.3892437612515534, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 3.8169440238956986, 3.6919240684458323, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 3.1645237888091975, 3.7807626977364954, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 3.2151436463400493, 3.786868380120835, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 3.061375976965586, 3.5078985054125713, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 3.429741668174202, 3.596278861709799, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 3.102645531895837, 3.477083556108651, 0, 4200, 13, 6, 20, 0]
  - [43, 10, 3.7388651619786373, 3.8308820022322267, 0, 4300, 15, 6, 20, 0]
  - [44, 10, 3.4425786887798675, 3.6148912032180114, 0, 4400, 15, 6, 20, 0]
  - [45, 10, 3.9508227290033138, 3.8146803472012842, 0, 4500, 13, 6, 20, 0]
  - [46, 10, 3.7448284185592446, 3.7355260594617268, 0, 4600, 13, 6, 20, 0]
  - [47, 10, 4.149470309733572, 3.9810830429904995, 0, 4700, 15, 6, 20, 0]
  - [48, 10, 3.164113148196137, 3.6593213065629238, 0, 4800, 15, 6, 20.01, 0.01]
  - [49, 10, 3.6671485049349384, 3.906446061563386, 0, 4900, 13, 6, 20, 0]
  - [50, 10, 3.6311890394660544, 3.997167388313836, 0, 5000, 11, 6, 20, 0]
  - [51, 10, 3.453500683602976, 3.8752371387257383, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 4.351708653897067, 4.090263684377154, 0, 5200, 13, 6, 20, 0]
  - [53, 10, 4.0480586809412555, 4.020854920210092, 0, 5300, 11, 6, 20, 0]
  - [54, 10, 3.4259270584719332, 3.8270260521697383, 0, 5400, 13, 6, 20, 0]
  - [55, 10, 3.8729565957139225, 3.8931315014597985, 0, 5500, 11, 6, 20, 0]
  - [56, 10, 4.159852191016247, 3.8790298882672882, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 3.652688523664507, 3.9023819538300937, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 3.276797656736809, 3.6403447670931737, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 3.819408698962877, 3.8377825745654706, 0, 5900, 9, 6, 20, 0]
  - [60, 10, 3.677429473774798, 3.837263075106581, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 3.6415101334443643, 3.8470524900475285, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 4.181054371842418, 4.095559255946921, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 3.6664353835531363, 3.7607008217730016, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 3.8324437388213664, 3.8535681060820606, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 3.719926913830302, 3.870197851537358, 0, 6500, 8, 6, 20, 0]
  - [66, 10, 4.022022810982974, 3.948221425217141, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 3.9205493538383562, 4.058876329536928, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 3.663475911461964, 3.864584489324537, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.829019257976751, 3.1309377436615167, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 3.0593082774056315, 3.6139156248012325, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 3.358494266167398, 3.6661808656420476, 0, 7100, 12, 6, 20, 0]
  - [72, 10, 3.66823665798442, 3.756377352294957, 0, 7200, 12, 6, 20.01, 0.01]
  - [73, 10, 3.136554556782152, 3.3783654805490015, 0, 7300, 13, 6, 20, 0]
  - [74, 10, 2.9421077479910434, 3.598463241570533, 0, 7400, 11, 6, 20.01, 0.01]
  - [75, 10, 3.2321317236916127, 3.6847038878665574, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 3.913643034570608, 3.642976843110471, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.9804464536989337, 3.6335163807830675, 0, 7700, 13, 6, 20, 0]
  - [78, 10, 3.6153849155285993, 3.957034099444588, 0, 7800, 13, 6, 20, 0]
  - [79, 10, 3.382671245836913, 3.7635970875248503, 0, 7900, 15, 6, 20, 0]
  - [80, 10, 3.382204079061527, 3.76554262208572, 0, 8000, 14, 6, 20, 0]
  - [81, 10, 3.0096962953471764, 3.6576667911832863, 0, 8100, 13, 6, 20, 0]
  - [82, 10, 3.277761449747422, 3.674350464530216, 0, 8200, 13, 6, 20, 0]
  - [83, 10, 3.768619750948263, 3.925537218492139, 0, 8315, 13, 6, 20, 0]
  - [84, 10, 3.1418212700513406, 3.6598316378303704, 0, 8411, 11, 6, 20, 0]
  - [85, 10, 3.8278014055692178, 4.002192238473155, 0, 8500, 13, 6, 20.01, 0.01]
  - [86, 10, 3.496628824943684, 3.6889003966903693, 0, 8600, 12, 6, 20.01, 0.02]
  - [87, 10, 3.6959311414408176, 3.6547031280262883, 0, 8700, 10, 6, 19.96, 0]
  - [88, 10, 2.929956399885071, 3.5673707896486637, 0, 8800, 11, 6, 19.92, 0]
  - [89, 10, 3.70013981712673, 3.691667496438358, 0, 8900, 9, 6, 19.91, 0]
  - [90, 10, 3.4354219640305894, 3.601367811816046, 0, 9000, 6, 6, 19.87, 0]
  - [91, 10, 4.12490647521511, 3.5296243399120497, 0, 9100, 7, 6, 19.9, 0]
  - [92, 10, 3.5255181148633192, 3.6965842337386676, 0, 9200, 7, 6, 19.95, 0]
  - [93, 10, 4.176199773782773, 3.7091846021851107, 0, 9300, 11, 6, 19.94, 0]
  - [94, 10, 3.7229599431809377, 3.83623564535979, 0, 9400, 8, 6, 19.73, 0]
  - [95, 10, 3.547138113904795, 3.660768838948457, 0, 9500, 9, 6, 19.9, 0]
  - [96, 10, 3.084172242150298, 3.6339317561320694, 0, 9600, 10, 6, 19.93, 0]
  - [97, 10, 4.004255651958992, 3.8271999358339013, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 3.8812287488122554, 3.9605620872270304, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 3.2839883387808517, 3.7389895995893707, 0, 9900, 9, 6, 20, 0]
# checksum fnv1a64 f12852cbda98a944
