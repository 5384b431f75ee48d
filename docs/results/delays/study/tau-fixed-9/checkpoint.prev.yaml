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

rng: 4120619053629379778 11567886448780902757 18385565455094228492 16377385261584110375 16169785761268704071 11643100182890403677 5774502624147591864 16572210114915961095 9392761669582947553 789143930624037313 4929379253080809493 18019794467237907095 324149775688408601 10857074377718740368 10896504779874850283 4952194875806836441 4996732238536293947 802465615374295457 17650983490735273156 9636154611064036740 2692174633582002240 12517860723154555084 17631371227794748431 164629211437403009 1929804630711501308 42344406503463895 14593976142618228637 10494426520890935905 14171755611577443719 13796658827265388493 1588274647327042647 12056356778209435564 5656005741207707118 17240513273105665228 10546621929659880951 15597093594278639627 16520742235443865351 13559467971480463968 598910015345160579 13145802621344590575 12021180029651744162 16721449520208173154 12539579813834727919 11250730599288099272 8888338274188773971 8969873288188013965 12553830878009303658 16661948451199659959 13424460911550024180 10305251114595252229 1700162935414642306 10679302515669387528 18217212836254742904 12334360050801440336 1166631218396988030 17986606076582348972 11500746432251103477 13230536885403895545 6352531980012697029 7970669701760664556 6029312123462254147 8996900042116550651 12337589169831303101 5942343571638575012 11927991635792825454 10787206576301302504 14507855889681700568 8384788157387169999 8545829027292131392 17803978941593261178 16481813738203173401 16665931171052310395 3219142574211832194 1217309538424317005 3543203861260919962 15958750897571740649 2487398909121202187 7857488004908641589 12679936259056707520 16981397110791806146 16843507331782784763 14545986234677148539 17587287285114659393 2189917108711440568 9117855733052068811 16496357959300515215 15601610739258528905 13774153658366970376 12496657910934931430 17231383047586413824 15246060409716802965 12384538239899800205 3508274109561137743 14010065954354002244 11145888222008413080 4181407981386218618 11312935786763896003 4556327916582205340 3511746195338918978 14064406405200240088 5743534152059805462 8620504393352191688 3574120853361716489 14287729220720545044 13007857144815376389 4397476700834885751 7149858004623744834 2561329739032825137 12424125965346568007 1060437420987420754 6574540708424241021 11511468083512333690 11758785955694768706 16782918328212147575 16845771706254254323 3904102491154850123 16105391393034404147 3010510374382999627 13493808347943500888 11201025910866240738 12111296754516788507 18149141413028434655 3874934866590301713 4737938470298087706 13114746694281307981 6031236571602661501 7218456319553902734 4718092972665214589 563056238049084543 14930757661525893849 4587064065657138793 5175337174829660681 2228152772401703568 4103362196832968428 15212137466612278692 10353949991929232727 15565781214274929146 16305105983027051815 1240658768658931498 15165982177744582832 9205431303335107197 15441022974915126424 10139964350203170885 7324026189067998844 8345684780487020745 6008619380193879777 9394182732010124584 10335072493278437342 6504883870317729252 10808791018792267516 7194042667259889462 16840652431927890983 12808241146883157689 9733499311970640633 2627400256317426164 14177403499779645092 15310389574022945817 14194727106189046957 2971588450977117669 15829420400420766664 10571008349262330776 5281264806635635388 6680639335775017953 16176687731795404589 16568741864911900790 8407789888896795156 8136576260893049747 15005582549052040598 15560673087753817742 5784365524965318380 13879660004788503862 3566168342244423160 6652922402952097093 10035574526740266163 714431403828833163 12183307802175901809 5562453394444859810 2928053708467821466 1208554830351462467 347724864886475713 9818794121916164414 5189223300673475833 14698386373937663572 16350402126520589931 3867771424659933043 13675358604523085785 13315972052776249780 6112414146766401739 7625908568109652703 9866868519656641106 15791925686704511347 3722165842446449613 10360584645880625048 4158045701729603391 12892957968819076197 17522803066464988819 7321044938876411299 6781156108141985393 10923871657901641437 13326564779057058064 11462789520182840823 7239364719303247352 946236961427985759 18066853867689785424 18196725658145483461 15267415380709282118 8242021154110864211 11918601855287756279 5532527912779189789 12610518176272492927 16673574109063953146 11360351381777378689 14317434158556122649 151604566996752378 14511616916151694693 13583937710811773855 4349603171209961734 10613357996211091215 18109065594087144831 11998321033685827424 8415688287206467605 8536225268843585744 10683477425390409170 14963808456594217430 1709543186187881004 10283073006478699100 980275767557476950 14835232408059411020 3920323509534807945 16365418519883978097 16699933376619602895 16025531491559513869 1643321990060479166 3144292075783008722 13426773007449274105 2481266460192367803 12527773293135098712 6950052967049128799 10217469161906679610 5858534136153401281 736339303281377771 4134213278008945233 15954939122299187635 11720361057364286305 2251500172608450656 14795212880260108709 6189585983849132633 4455268714104939306 17681113845886290501 14305626771945100809 8444816872675187019 8712244930841244432 15779058419153251627 2894620069994367534 8375889633577783338 18094234257052911850 14042438092788452646 1666778276771838340 5226293849773345800 2050769489715822245 16267379905079752478 10686801144145209180 8562925960666198293 2627829443120212214 11349647438739813315 14387992623680658075 4056227345610898882 14998266576034830514 10892411664241667816 14499394106042206493 3042417494580094782 16257220385665618224 9821164493625641476 3558487385909874857 15156320098448169277 9594364442000221600 13361939632207802821 3948018391215209524 5153943521037576841 17441964573329966996 17621189003350921717 8504909723643930447 17280714093280897385 13991478827252971061 14411314532168438709 7125091051255661768 948698972075480550 8166719481274867932 16503759549780518091 5667192801359760064 10133847977251909841 17992943196079207999 7306767956063356566 6568681639629348031 5076072227438859899 17700444004614118871 12965700574373578567 7999029291730791187 6825475267276986818 13254950917364529980 3141610914674373289 15632232784675598976 8611787883714643152 6761314975052650720 12453542286154955212 7330838146862290481 16355326054635405715 3578319141609327568 10496646221272549398 15586780115365712322 17205620895090302062 9925546571848111301 292
next_genome_id: 10000
next_species_id: 156
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 14, 30], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 6, 27], [13, 5, 29], [14, 5, 31], [15, 7, 33]]
  splits: [[1, 6, 12], [1, 7, 15], [2, 5, 11], [3, 5, 13], [3, 6, 10], [4, 5, 14], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.505986913673609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5896328242384268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.946870651466852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3041182240540636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7180069714602477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1130105368665288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9044122590140535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12856852057292975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0088218024194102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3891581757563194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1486534826146464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1264205272769397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0523447953416802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3244466310828313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6757238820964875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8554039079904608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.956517662167453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6889874948787493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055312392181755377, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2698011830989062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.537334036377784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.527268959565847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1964555613703514, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.574661591216718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03482633125790563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3601448004621495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1565064976942336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5291491662143751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.378097879057671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1218842515622398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21256663029969797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3774141901126287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.963736574801096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.789792579192242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3195498008608417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.517441548612636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04743121724814425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.845782280559446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8886791511619423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2151209632730453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6271231128428747, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0580888020367214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2070919264158289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16290167131496552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1589267177509524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8555456182915657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6123090012428044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3420631042209819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0885091154304176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4554540128095155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1095668935924756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.204239618395409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6763598405677519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8223956392383378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49131219808180226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2123534557836726, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9670611232291539, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7598250046395862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8318599521682297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1651492768458305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.915029971794165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22603564425867617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.02311815439108955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38075576470417527, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7963336141812295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0255561176891352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25366051408120804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25164992994370156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5464685023771514, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4289288413630162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.396443345476592, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.643431931261474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.74987662955593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0448364371412027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3334245946514247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19531222789830305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7406656143038122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45797324651715027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3163495852300059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1670359975759836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22552752770506435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.443858095330661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.266830218405289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.907718465460601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8844845400534478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04253305201166946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.74745392180411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4978383523641482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2656943824967348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.390971838821824, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.103926807339438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44017348585087035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9523027189465135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.23559239871344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7376366102131344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4752534220678054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.945238466138139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7740962019166377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9777242162764717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30080816193722976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.018981148912813328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3196429076185332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9152298230015785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0599144055576404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1167286014632407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2889739995327265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4245868999870204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9793549333665035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6206431364176577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5212572429517234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2144510881821735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9805361419428653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1153755032043296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2701089064704848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.704405932394216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.560865497270317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1418742311761685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0138932381169896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03288840295323303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08164565673713065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48263935614708275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5758454420389411, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2192906096546037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7243901205543286, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4601096345062111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3111684963563965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.65315584138765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3647960665051001, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4271161053635397, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08114328879810795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29746804815588834, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.573138600714494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9812806465351183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09743588854595905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2706281542450828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7196276238428754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28664718442107906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4410085239898607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472050544974467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1852210448705518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9713870167558232, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3238620031965929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9342037777837318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6247986961447345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24329802898942576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0685891167255798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2516227107695908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2847809749390142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20359597161183915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9595831259157391, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.155807809022581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28979246716954377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2402562962927381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3531540669570614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5025359848975626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7185400394094774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8847174410097551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6846548382185147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5096805271292859, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.633941605644581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.030601824217694806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1294273965220338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.6026539054033453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.19776735253513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6132759138567101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5698983638477695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7087980824465058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15563705165374264, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.660747215016509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.115859945578007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4519170871820075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7963522123962372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6056399935293831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6467967430955261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8831274587798699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17443770593322858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9923461441688775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.84863431382866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.27520140678798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7405096617618586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.615712929419936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4519170871820075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7963522123962372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46049385097679546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8831274587798699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17443770593322858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.925907755078933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.739798905196746, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3904127817977485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3452404533857236, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7980171002845036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17487894798628842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1799953890020625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18607876301552628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8171484884050623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04241211720550886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6034653878336179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9423959606424659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8831274587798699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.998123368346746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17443770593322858, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0995863906179193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5737050519642779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3862472989268787, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1950504327229068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.115859945578007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4307968151083357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.222098527958765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05470935701835547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5844773748175276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09636489643382662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6467967430955261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2129444794522812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.814472850368153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3026865985864069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8118986136726054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7494675138751499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3862472989268787, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.131465651219948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3632650890832739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.115859945578007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5086699308694853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6004697731361708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5458395893351072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7963522123962372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6056399935293831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.602198537911168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2250734394279346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.928085345484972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2372584640758535, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3862472989268787, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1950504327229068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.221493022518061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.115859945578007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6642869190268192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4912026405378176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7352925296445487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6600385026195827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7963522123962372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6056399935293831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2153582626370962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9631046512371637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5828031679820888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3181244548088955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.242872428342775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9923461441688775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3862472989268787, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.462271919735051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2599542259784773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6978409231017457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4755418151046346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8047248824875934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.288521475889197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3026865985864069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.925907755078933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3862472989268787, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9076709111140944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4433178695280269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.126264300397005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3187275513718957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5339436622764232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9748965140515127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1969529557909087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137388086643072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.045170234915380164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44181115143424804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0958376636148857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0498467844559847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3261924735868781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.597567382150605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20240061771694492, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8247813159019937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029388847929482542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.159619822238364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.053781884485188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7077776791110701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2097789259322974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20533972095406733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25680674554294347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1631271637475793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1478489840327059, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9685588859438523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5179005350758636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3128618573760451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4273802956678043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5541621534947272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2302024426790463, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.131465651219948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0990175983761396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.827215491111277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.331545115959897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7581608473649943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7352925296445487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4519170871820075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3902497493492194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4543450512570694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6467967430955261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9423959606424659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1562968983915636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5120601500118345, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1806325981515853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9923461441688775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04443328043787048, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9447734524455389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5362727906302017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36380749062637024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502999297602864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010835008682688885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6425275421168073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3225191720056859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7677370958039794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12288061911681425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17352324635295227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.826925238021666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.758122545528007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5641187205456832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5422989207279502, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.440639469808829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2597531554694792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8560539313261639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2936928467553477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9577761165080739, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9276177407129949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502999297602864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24225952753932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.751995965652236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16494913469026196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664328113031475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0881691605587781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14096237090636332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.381420061802599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6931718541184169, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1344289091872497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36380749062637024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6626955678316795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1914567891939392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0331793195654653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2603646639343166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16843919677701846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31148852429225626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6512308924904473, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9104417041771948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4593386261986603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.862582464133871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22245277601284752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.91822356656697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010835008682688885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6139368702849362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8934918938810541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7823254420389192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0047934272827146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0502707067088857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6846326896523958, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5768930821819381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.88454760280668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.311236316880762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.430165296557124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3706048182692382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5128026638310794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28580691382938483, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0405718800394967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9447734524455389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10090340178203805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5496663303323215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5362727906302017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08216077737011163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04960106073895243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.088133428476786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24225952753932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8269418031274074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11092029495467637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31158662536366466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8860248021295098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.644140953966497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.555264438976961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5422989207279502, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.440639469808829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2597531554694792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01924866038457307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3870363677993636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5878943133224332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.736214707074957, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3324351833531965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5491518291161261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9026901940796048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.20843106137605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.413664504457051, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30056290669919883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3824885149055448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4711391585322349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1996521322618539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.278472846574628, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.654751398530547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1979780109717435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.76269997544238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22491537458028077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30183427602085006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1254557241634704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6851946491494103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9931425851135265, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5492823436164866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2006036437400511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5664027147567073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.834609088011432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.949957969309633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5516870435070109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0802119145329081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3706048182692382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44849368091101094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6430984445768204, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.654751398530547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08648240744070718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5502999297602864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24225952753932053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08340108838490667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0331793195654653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4664328113031475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31148852429225626, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394315545913948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5664027147567073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.949957969309633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0888751417373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0802119145329081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5192060018080389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.439228015054848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4379515100478768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.414315815331693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30183427602085006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5000494245986771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18875546226037157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5664027147567073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.949957969309633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0713370090085799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0802119145329081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7193715399793303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6451902761836366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.939068516090493, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7619544906901345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.48162216201555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5522136167101309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1103824022153876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.587609996678714, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5362727906302017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.201625001630678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04938053194699321, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5216945400181883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010835008682688885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3225191720056859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.014568424467925112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.826925238021666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9777767025860327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5878943133224332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2609980879081978, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.859715882125653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3078841716436047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010835008682688885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4703022424457792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6799164172949753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8281489640790619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37669410007441195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.047219065625288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0824450688632292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5872645804868348, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.440639469808829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2597531554694792, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1749312737180775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5878943133224332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9577761165080739, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4081348208216282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2580740325012756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8002651590826682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0331793195654653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0847330516574955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6452310727350504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.78962602149821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24846712521547684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.6865949510940315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7917350266322071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0992016784103387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6244955341451282, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9447734524455389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6654545130719436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31967882544114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40280645475442634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5362727906302017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16234028054933097, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9741265275124558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3541664654331924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0149372022007972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48963364303523144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875136787659352, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5723123391857357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6446375009474514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26395306380592803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21455429279168417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.666628385151337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.20562083326621, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5330793399333844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5703656877923522, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1919762500309738, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6612053940713065, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12260002507323212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1856981711869672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4687646660193463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7055484725418526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29964593167584447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.638318636912532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4107948805821624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7667836849750401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2258580557921777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6831433805668625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7230845365645479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5262222848892227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36891760288022035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.731645368556661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.421889769744671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1036659063913035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7401543097649178, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7055484725418526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7196793403697885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7667836849750401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2352623472513609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7619636643352468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7741575082018861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.064682017247397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5456827949860199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3546826341812372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5376225147837037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2859699942158898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0561990026109645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4208049624421655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9138856733868641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7842613933723115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4742314498619363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.276431012871503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5978698713834298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42160977432842806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06278129327992599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2258580557921777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2502254020120699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12128754624933769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7230845365645479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7842613933723115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18333455789666603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.3714311206775935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.421889769744671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0243312500344688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9599571223142177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8572684549529023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3277128018336708, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24077103847212394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1155021974963668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.86098671192959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37941697454447487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5558532600336741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.136582771762578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2258580557921777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7230845365645479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14331295745881456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.731645368556661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1036659063913035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0626178391250336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3414867055058854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9475925424110287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5642851664747048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.708972788034032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.340095086988203, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3882442661834262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03999840435829838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6007088657256944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9138856733868641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7842613933723115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3211678081900275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.016244520750692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29680939750625523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7055484725418526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4107948805821624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1108403641238116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2258580557921777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6831433805668625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7230845365645479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2283970229673481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44701169797965845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32512890868608924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.731645368556661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9676818460365495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1036659063913035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.106497528361461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3733836278831983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9066402390570288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.258867321200968, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04593951219136061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18205608176236968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07216029973162663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20658980401042393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3093713435451142, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.156550455380225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1832789812732314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.884578280637806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7529000036335747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38240377899219236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12808550610019753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0389868463126075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3048266892538527, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7355135182714096, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9619856469556192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4610439748894998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2515213873852063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29243632144974363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4057716702189413, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.858495427629199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5239429944543211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42337123162840085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5076941214875085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37509843168524637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.399061061365137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17521677536968328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9138856733868641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7567394457740854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.365190464435247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.16392494695614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11212259377399392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44030741693921593, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1972963117107246, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.595744995869591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3928950088282285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.258246074085448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2288787840377533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2444411773284134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39425221210898936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3687533901536701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47630396795402796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.89321302444691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5370302774729818, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2247801114388956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4287242002658143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9890697940317081, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8222071318712434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.905877245565407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.233852863567019, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5008076680815914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12922721635833662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8795767553047418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19572352400350668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3469011095587673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7561206146937138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8317465795307575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4468289293949876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.029536787425100353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0835325717207747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24267878442436353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1707713179642334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30853515615994764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24924046770269473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3839857544114279, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4103514779039472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9929224770431762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9646244996664626, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8801941889596716, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8763441846398006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.014017289986992587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4337863440131905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803737383546014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8624436924511383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20893301538763864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.61029077420248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.003053707056455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5230371268800644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09332131809386895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.032658533318626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1062108584205093, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8243886746762723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7816622396995405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4973638516077058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2486942039949653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24715835951258952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9119251369696275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0228004112308016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5461207066314295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14983126532784707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0665584687050127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1505767116939493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8448405913178676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8540461160035172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2251339673306983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2214952005220527, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2585565146684068, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0672310927831823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43500908446596925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8725463540651189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23411839506439414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.768749231142658, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.256731460198994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8848561832925835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45257401296026134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.008735875031705642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3870765420797113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4709721725669376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.986825700521059, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1328152849733466, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7605271770708277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3349902891511248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0986351768468197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.026107936866996764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3559642914765546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.707527912807557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9016847469596232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3412136225940148, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8208705099580385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24898443437862294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5218882341282756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.674174142401556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.040569809802784906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1522706541581436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.373913295791582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6512544645313373, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.478839790226979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4238120199752033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15870980953592922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.362586580682833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09141814852820485, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6607624301346324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0590657686879927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.491961793965346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.494448456004859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3394187325039666, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.029857023519101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9369122335214193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7364417870965063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.33089920722048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13322221933381906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18196227989899544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.740664056147112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5115913090569648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.04904723866661, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0688849664003634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7062769531794663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.522003899912002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40652876407526906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9112303538221576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19515082237118928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0063764935565782666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8461372254522758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.049164542030404546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.134996692440028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8211706988483698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7102447127515226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14552575050935934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2407538902472437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.505045451920652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12629159426153103, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9933230098937065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.295020974789104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.840436449401021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5940521324541996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1476855131247201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2611038312108479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8679562370968497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.661867283038101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5475178176818765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9560613798812736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19097593001291674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2102589432921756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0143106884221558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0410210075752047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8845007788906947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1419586747211268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4877889884297213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.098684804675616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5100047900437203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2812157740978274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5570193494293656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.285690237931927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.030691796812787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.52735984651616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0122400094417205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12178058681756618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6079298086612154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2523483714263417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9814811761130622, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0266922858809089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.486003336536728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9092066031779269, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47794238397900934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.2921899818948575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.779342254911098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6587954486732008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7652838740201633, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.296391939574361, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.069671605435865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17009657955840368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.292604766048821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.178314032905022, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.302271818618662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3349159384177329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26630427638783394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23520893793773792, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.744934649096864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8019547351417733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7720241577794019, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8518289312760274, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3070334563902918, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.649702282381003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07546030923123198, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1934565877519165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5351827256569517, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5408977628916865, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.097426827524675, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.184452895245091, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.45115046431470524, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6169427637310423, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.5447733753246573, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4379868298518365, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4847602701202662, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.362438265203087, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2692290379943141, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5329734183830848, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7254735621556252, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2064223291898513, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.32288263075323687, enabled: true}
  - id: 109
    best_fitness: 6.911266492199505
    last_improved: 88
    created: 69
    members: [9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.660747215016509, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0477369713496039, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.8141109515455582, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.115859945578007, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3796973291986663, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2981861829664555, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6580302058875656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2546688933696741, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4519170871820075, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7963522123962372, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5669813793616173, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6467967430955261, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1865278179803176, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8831274587798699, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.258414198020844, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.17443770593322858, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4585287795209478, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.3451264283319277, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16416529295366966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1000879975983568, enabled: true}
  - id: 140
    best_fitness: 10
    last_improved: 91
    created: 90
    members: [9938, 9940, 9942, 9943, 9945, 9946, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9956, 9957, 9958, 9960, 9961, 9965, 9968, 9969]
    representative:
      id: 9893
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3260151457088916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.01176390059984625, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6314923586923782, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0050306430682732, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4991028774708535, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9649882866936534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3939468165076542, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5387332438331611, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.14255605934215512, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7043361248701145, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8832227125185672, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.06282416663343493, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9184093993642062, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.955817825557825, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1800610469963602, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3465166498359824, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7920108078990834, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.25502778962610906, enabled: true}
  - id: 151
    best_fitness: 9.5694817370433
    last_improved: 98
    created: 98
    members: [9939, 9941, 9944, 9947, 9962, 9963, 9966, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.1206127153812333, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.016460381631429, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4107948805821624, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.384766275525549, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5385313277998072, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8034540186864523, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1067166106460289, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9538200151738174, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34905065029953275, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8158072700132851, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9824524713949614, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.257934730314403, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7072821797803706, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2045806737155806, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0818543794671795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2684269893849399, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.1006875596931307, enabled: true}
  - id: 152
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9955, 9959]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.727831166618222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36380749062637024, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2630643137014976, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.44114503972606994, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.100199246512637, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7667836849750401, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.19920020333096655, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6851946491494103, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2536638522626928, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7230845365645479, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5872645804868348, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5664027147567073, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.023009511317890807, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.949957969309633, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.68338115360529, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4003453915710522, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5192060018080389, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5898762311184524, enabled: true}
  - id: 154
    best_fitness: 7.682185430631632
    last_improved: 98
    created: 98
    members: [9990]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.696712111514399, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.09422206323437626, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7697875067522313, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.2633592847088445, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.722702383801909, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08152989749911155, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9276407248350593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3324957927553247, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3641415854828254, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7022435634289675, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4187228795498831, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5552828139126751, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.20696684737311344, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -6.436063904030502, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.6767594205427443, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9620394624961137, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0153216433893455, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7242572589660687, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4487702405302922, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9964, 9967]
    representative:
      id: 9964
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.3882442661834262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9494729908179456, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6174914132308875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8031462157978004, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.03999840435829838, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6007088657256944, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3252000129740012, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.032786729141249055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.05079374488666841, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9138856733868641, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.021939850297449603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2463879238629456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7842613933723115, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3211678081900275, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.0117791171080945, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.016244520750692, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.29680939750625523, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0413123470276424, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4607245595002918, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9886168313879772, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.319229220203659, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1507436172993165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2639509842163998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076395539391037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287871304099927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09694081449664682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34307562686999654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3627299675607538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6932943184656458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40977306376969214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7141669134151498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21621397181897417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04895123682546365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.022347120527032693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5604215031620035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9074460977300336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17431126310270983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11044981292398681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2447877252627195, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7478146906027457, enabled: true}
history:
  - [0, 0.5791517265799395, 0.015250856385531324, 0.07805935417924637, 0, 75, 3, 6, 20, 0]
  - [1, 0.5791517265799395, 0.014140801961614017, 0.07407580343030788, 0, 100, 6, 6, 20, 0]
  - [2, 0.972252553863213, 0.02330371050664747, 0.11874821075477267, 0, 256, 7, 6, 20.01, 0.01]
  - [3, 10, 0.1635747883763578, 1.0155039602399378, 0, 336, 4, 6, 20, 0]
  - [4, 10, 0.16619772681416445, 1.0574972041131698, 0, 420, 1, 6, 20, 0]
  - [5, 10, 0.2139579349752215, 1.1112141068263839, 0, 500, 1, 6, 20, 0]
  - [6, 10, 0.22039574818558286, 1.0712576324503416, 0, 600, 1, 6, 20, 0]
  - [7, 10, 0.39954740744048467, 1.5024579783291598, 0, 700, 1, 6, 20, 0]
  - [8, 10, 0.302467317111204, 1.2322163838717688, 0, 800, 4, 6, 20, 0]
  - [9, 10, 0.23009690066651053, 1.1427473076197492, 0, 900, 3, 6, 20, 0]
  - [10, 10, 0.28311152576225235, 1.4121604548835514, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.33466692201294485, 1.354856883642263, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 0.35931210884369436, 1.2119244008975618, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.520572112305747, 1.6588805766952492, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.4784348862928074, 1.6954650554084059, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.4626194280528743, 1.5557159762299377, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.4125594623170533, 1.4518364758843552, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.4877873189961187, 1.7457708749948626, 0, 1700, 7, 6, 20.01, 0.01]
  - [18, 10, 0.6257592876271072, 1.6627882491122914, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 0.6281491998373913, 1.6349072096840929, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 0.7315298931819995, 1.892200984234436, 0, 2000, 11, 6, 20.01, 0.01]
  - [21, 10, 0.43309088925760686, 1.433007657716275, 0, 2100, 6, 6, 20.03, 0.03]
  - [22, 10, 1.0347769838269358, 2.0719530841631824, 0, 2200, 7, 6, 20.22, 0.17]
  - [23, 10, 0.5249686361349718, 1.6954962470913513, 0, 2300, 7, 6, 20.48, 0.43]
  - [24, 10, 0.9223490410708756, 2.316884878182001, 0, 2400, 7, 6, 20.06, 0.07]
  - [25, 10, 1.118521269209241, 2.478277083325399, 0, 2500, 6, 6, 20.02, 0.04]
  - [26, 10, 1.8114725919916186, 3.169238401851398, 0, 2619, 4, 6, 20, 0]
  - [27, 10, 1.6730197529737678, 3.182591839382619, 0, 2710, 3, 6, 20, 0]
  - [28, 10, 1.4152538910272063, 2.916376308893079, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.4960663084697432, 2.9384249745017104, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.8903544421306586, 2.348144301512509, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.1001977961128009, 2.422812223604359, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 0.8984426332594622, 2.1806864899620315, 0, 3200, 3, 6, 20, 0]
  - [33, 10, 0.5242478420651446, 1.7501698579903342, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 0.8319598198866994, 2.2025948587932156, 0, 3400, 3, 6, 20, 0]
  - [35, 10, 1.0577021250158112, 2.223738246002226, 0, 3500, 3, 6, 20, 0]
  - [36, 10, 0.9545484503881363, 2.2399352730861155, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.8250909488496275, 2.116986338126306, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.225737137872094, 2.599656909621115, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 0.9499552590690058, 2.1311841242383203, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 0.9209194020347106, 2.058621874820154, 0, 4000, 6, 6, 20, 0]
  - [41, 10, 0.8798413161894998, 2.026737739203947, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 0.7375392360261429, 2.0705781677049644, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 0.6906727173580434, 2.0160970604547517, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 0.8759295689551759, 2.1329283157185546, 0, 4400, 7, 6, 20.01, 0.01]
  - [45, 10, 0.8349938288452775, 2.0031859819831452, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 1.7184547650527768, 3.2404965573782456, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.382220495373251, 2.824250395249108, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 1.1107300555955109, 2.5804766235481127, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.1355643089822842, 2.5969236639977322, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 1.3695979344301517, 2.8346017594875095, 0, 5000, 4, 6, 20.01, 0.01]
  - [51, 10, 1.1410722966807625, 2.5931960682494637, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.3648045768532313, 2.83662565089432, 0, 5200, 5, 6, 20, 0]
  - [53, 10, 1.4227135606441923, 2.7235729046396995, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.5155255699151937, 2.719369543004369, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 1.449007981869084, 2.842964412489402, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.1761118842287066, 2.396004399688715, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 1.1769589847538995, 2.476934257533978, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.0316812238426638, 2.3154697450783392, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 0.9494776716336105, 2.3426359587446757, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 0.869233578832803, 2.1053788424498636, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 1.3015548257711087, 2.5358748760193506, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 1.1487066213774613, 2.341950083447397, 0, 6200, 4, 6, 20, 0]
  - [63, 10, 0.8613112948867806, 1.6236080515612619, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.0103501302804205, 2.01462221449736, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.0423107654802797, 2.3303510472133913, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 0.9666488479514134, 2.102527617556997, 0, 6600, 4, 6, 20, 0]
  - [67, 10, 1.244137647596757, 2.4127694073896615, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 0.9738959361492229, 2.111687402135226, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 1.0929705279798803, 2.1642943323103143, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 0.8776417484845754, 2.1086889167450598, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.1703761033792126, 2.2607004720035073, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 1.6414808221971413, 2.542483296029727, 0, 7200, 12, 6, 20, 0]
  - [73, 10, 1.5425446704791697, 2.4970790339044258, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 1.639927268214116, 2.7340672859835293, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.5115025694705064, 2.5052460037004356, 0, 7509, 9, 6, 20, 0]
  - [76, 10, 2.01589360979311, 2.976293651986469, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.3456964696156595, 3.1450572176228295, 0, 7707, 8, 6, 20, 0]
  - [78, 10, 3.2093246992877478, 3.689081852195934, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.7094082211570396, 3.452464478327392, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 2.3535863741411673, 3.3925069042107348, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 2.8927089635829737, 3.692336822203653, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 2.604177656177456, 3.632757529838236, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.7962937552541645, 3.052895516463619, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 2.339138900656298, 3.19552328676697, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.298206228417482, 3.2226900861897456, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 2.428382937456266, 3.66136188564735, 0, 8600, 8, 6, 20.01, 0.01]
  - [87, 10, 2.0607986315475277, 3.3579871422963534, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 1.9823449503144814, 3.3578540111794584, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 2.331098973424229, 3.3795927289033276, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.663327981980131, 3.497021431988402, 0, 9000, 12, 6, 20, 0]
  - [91, 10, 2.3972305766781794, 3.1984538818882835, 0, 9100, 9, 6, 20, 0]
  - [92, 10, 2.1456054343544078, 3.2969455317694516, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 2.1851168830483303, 3.2880137378556467, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 2.0451683649125845, 3.1987831965561804, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 2.3360778044107047, 3.1230305907443046, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 2.2497927610357435, 3.01044038382144, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.9843695694499275, 2.773247647655307, 0, 9700, 4, 6, 20, 0]
  - [98, 10, 1.6376941610900655, 2.763063438970864, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 53eab30d601005c2
