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

rng: 8556538386755314854 2684797314891742591 9309840909111742801 2562602906741395731 17334912724315343503 17676592728854192309 9619480387905430329 12578023412241563107 8948468782218839474 2908405336978472393 9382226583303941003 3013971107244073514 7934399897697226278 16658395167056440929 16384335454489808611 839279193533166422 8099730854586660530 1315126115886304315 7777914128331111103 5278330803972630638 5381411780192963933 7253291935114380378 3606031202526257341 14268299773974987640 5729509965283083859 6005211646979237224 5313052704727410759 15334330587869079623 15005035221959163919 11819175724401815093 4430922259530896901 15763910734642201667 1633210847248063404 15311404623636082332 15188981029991188798 11164814543236172909 1416134408095724222 13533946878614044071 17147614769945011968 4132812332542314218 4853329067547554875 15725401465511202208 17148398811705690985 15490208741897680578 14705232748048906878 4765671884456356898 11804482318995839016 15867620758752999483 4475069677866950732 1479054263081481373 13578209319210374547 706270602675552495 14716558690732517086 14554671991394336025 5483639162954554487 12411545027473585567 17413139189738311834 15668809289013675846 14048313922730874803 9676856709143073577 13943061522087819198 16841450334874805985 3450223824261716307 18010959694168169049 8401278997691142560 15079082003666833841 467836739423774503 13369690255613252301 12082708953036788120 9557694592308519305 18142570943700315953 1901438173584291203 4734698313431727030 18395233838714085033 4448045051667829260 4506557719081182150 17324067868082250211 1638800341033851566 6841859159094441765 5793409973240117524 17328654242608096001 17325507184495027416 18424816764017242407 8276787964990916164 13396669890996356235 14919265553922966874 7974205396800261452 2245106583467774967 748703917003554242 4037566675915197612 9205217600621849743 17036453452183044506 1863704920586003869 15309752209574713166 11963456861206708895 2341095740629826447 4649392658990072327 829766200307478650 6988779327135758054 10956120583752885553 15220479364992223636 16760401881818995252 496021822959280638 5667385861004707062 6777634166924267518 15050934129090571870 18007632490162071427 5896684619730750084 8959426970249453934 10569177275929397720 4676936338896416584 14095583879332564004 12765115612490322608 9234880131533666936 2354811282377631623 16945739668200126288 2247812459687310281 11923486964890682319 4295654405249873844 2712696415595247174 16156743597519667618 14945652269330654352 14523892674092312490 164186766229617490 238430031314079601 17647275923654274699 17383523029886489343 13800748647424106984 15061541435482079264 4049784844950271052 11382383319590217362 13941298116768018785 2727705463829051315 17589539604135563548 135027981557876005 525004688868080746 944676322924015014 10118771839563244148 8393668969960819776 14345596526248236600 14660332707685921402 2666844836155532310 5865681373544189124 7829309459606049711 17470617205589138172 5142922745178624175 15672897937570721178 7636144172831864698 8500903563946179896 16800498756730358027 7867787074376461813 13630807005648028221 932728490747991371 13740150575197800459 5177913672466969590 10213791128718183672 13847931074743693196 12513526159342551645 4050274724516843845 6191330259546416453 4911252934374707058 3835935461457714708 18320096106200034596 13762376413167076070 4376073650952683893 2051404022141116405 6273149427778712326 14068882811272770419 15270035581334396346 18347158254878207834 4007598968729737262 10178744253281621474 4023618148431617417 10832195023789811833 11313147182992552242 13724883423370733484 255124763613200760 14417881963331397112 17176162792003483574 8252035767318592196 10423785792338609636 5313288554589574585 13580620870248917108 11956920204016836383 14366717646826521589 8835307192720490773 5697523087130475154 14904087180532410840 6195083576849346991 13061222562698470110 11843341410572700990 8166064548212029277 9197074432767255605 12313153546353474915 12928610452673224047 11690882610129330629 11141923471644740428 15594323431914697484 4107977640899858910 9835625491882381465 13067366016467060164 9746342127969686622 13607433275643078961 18413990552563009702 13591593264352126949 8434332041982754621 9334544038533057558 15348407226253979568 18209092180035304836 15432975834548576968 1706843736258917389 14289379297478197275 14138076169280583757 3751408740651493241 3889136176207138974 194645050062634690 5278062499552127708 2671712771333494779 1610639754994408098 10775409552368239834 7562975415034277752 8360837313357670901 10417644455226320692 13645210913453308087 14275425020755600486 10168509747840326134 9458250556114647060 11421896402560042028 2921336269879054056 10823120152124763507 4932580939809188531 10752053826326055869 2696955610772455071 13219494409545897486 5277123612825987350 9331659237412402364 3373567123756683816 16567871096741007445 14685260810391857186 5456646592453760166 8349485095453179352 15348831464072952064 5508646174137738186 16216462753425030394 1905425880403354741 3442945056067162709 746360584657652700 17655357420695960731 15106771125250620621 12144879511909997340 856530526389657358 4259638803409121704 1219470772943861112 2468694301855188287 12236394127652662688 15921918616499635805 8270730674880731361 14004826820075079683 1313856194399382117 1365479218841794325 15706935704131146377 5092678004788391661 12553123649503976037 7199785004341848489 2063518560233863329 17489934801551997587 984217715513232255 9578915961701448760 8142133446723274759 4038939554635484746 10341933808838299928 14394244671307993369 5078799444751129645 3507688840064014890 14415453313191352316 6701658990070296241 6991080510963263307 5624764642312847461 5234696571291353886 12467189550894560233 13835185741586138417 4784526182760855149 2675140027725430748 2908654302225506463 13931235191011127473 17701965984833678164 394732314905368521 12878382836221581592 5291409742087000641 12473522716329184074 7443864303379343331 6710869321489721191 1198100419404833516 11633611547414774057 10920080590772646485 9403100666292373459 2255712063293753257 15569354998962603730 17959505974553246352 6716824968856802889 17025674378982895001 6582766160014220129 1634673998342557314 9546765122405443737 5191408793232775216 18406091482934097477 3239785666340129953 17420761858190778826 10226485477908597610 5968403093932671579 13580015232787847031 12158941319767342763 133
next_genome_id: 10100
next_species_id: 54
threshold: 6
innovations:
  next_node: 14
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 8, 19], [1, 10, 17], [1, 11, 20], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 8, 27], [3, 9, 16], [4, 5, 4], [4, 6, 9], [4, 8, 24], [4, 12, 22], [7, 6, 11], [8, 5, 13], [8, 13, 25], [9, 5, 15], [10, 6, 18], [11, 5, 21], [12, 5, 23], [13, 5, 26]]
  splits: [[0, 5, 9], [1, 5, 11], [1, 6, 10], [2, 5, 8], [3, 6, 7], [4, 5, 12], [8, 5, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3362764568542477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46856817275007057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9583238378138069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47957009536351825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04616689257547829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6389123393987908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05528656409296284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.845670996905722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9583238378138069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4889987470512065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48055365952046136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8968358691148568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0139447754060666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9373657105604667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.959820635727077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7920150170094598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05028291954845737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03600460471462402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12630808814761718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.737617343338238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.926620943628044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.21320660369352384, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.12832818142012692, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.2203885491662791, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.1448396747625873, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3234368567410832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.048311059073155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6273337559245313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004260221504443412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028913927065184364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.013534465435497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6181761698760281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.544720657601466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2276706424620392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.046208378500369046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004260221504443412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7371091147798577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4138783622058362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6273337559245313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.511767084947929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09007495181971205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5706291682441038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6181761698760281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.544720657601466, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6707120677413876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.355708414975607, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.21320660369352384, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.12832818142012692, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.2203885491662791, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.522307447948285, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.053969270643095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46344823425946735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.938880665029793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03600460471462402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.942562532828763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40266892808396704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9427638809140825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7026027189578448, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.21320660369352384, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.12832818142012692, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5263426818095943, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.22704431861599805, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.736929140389668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7291189850212328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5366005256845421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03600460471462402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3709773682212029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9427638809140825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1774562353415996, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.046208378500369046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004260221504443412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7402540633380299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6382939828736887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04073829058725581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23529692567996785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.511767084947929, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9735857768662264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.938880665029793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.759240492649716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49957249856240404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28182714681958, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.21320660369352384, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.12832818142012692, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5403244378163379, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.7884222587178288, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004260221504443412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9265854500961773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12596051213774034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.046208378500369046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7920150170094598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4138783622058362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4046795778162116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6273337559245313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.845670996905722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028913927065184364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1947361104058447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6181761698760281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.35549160000357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7118685037871737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6707120677413876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.355708414975607, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.21320660369352384, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.6818734261858581, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.7714721754060774, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6273337559245313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6118500318686524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.041409570417287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6181761698760281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6707120677413876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2628877145987471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6305034181995335, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0562606779039827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7681933013915443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632573155443108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.20842042270427052, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5202763427797947, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382615682562768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1288541867279138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.310681545722386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8630930925184064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1725635066785833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.5286197264675357, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.14472234546371, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5469973732108463, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.1787405078860438, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.759411692065142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382615682562768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7442900932458127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.977213223487233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.68475271053931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8578310932422906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.5286197264675357, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.29269123988795376, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6860865803685232, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.5076837968251349, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6930213273279227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382615682562768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6671398814762457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8334775244691834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9272642137747078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.14472234546371, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.35342017566200556, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636068281522543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3809235535222624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.399069678629185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.68475271053931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8578310932422906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.198586954682414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.8950167746186461, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.29269123988795376, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.4398004486250021, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.5076837968251349, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7945118835576266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9636068281522543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.030522012001636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7442900932458127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1243039712355527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3417414002062533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.06459807516637223, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.5187469611052289, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5177952121286674, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.9759609649670327, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6930213273279227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15599932293026342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3328647397107407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3451870240165125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7939235579102477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.341760263007851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3417414002062533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.098234735960978, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.14472234546371, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.35342017566200556, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.4078376583058712, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1346026986577566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8998903122154926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7681933013915443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527412937794147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9677902519901544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.20842042270427052, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 0.9045025583175108, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.2233703140783365, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6930213273279227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382615682562768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9357571817377146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3451870240165125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6925465824514196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05439996734960917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.68475271053931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3417414002062533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.5286197264675357, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.29269123988795376, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5712487945290622, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.5076837968251349, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8784641099586707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0562606779039827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8334775244691834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5497875270745642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632573155443108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.056546544193210535, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.20842042270427052, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5202763427797947, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6930213273279227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5207194198824374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.310128135016301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3451870240165125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8334775244691834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.060481088048226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3417414002062533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01377117214173762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.4742295881354883, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.6797376704650147, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.35342017566200556, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.31615570549299987, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6889948012557279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11984364591929259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.185023101935347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.004518109634035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632573155443108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3063272877670943, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.20842042270427052, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5202763427797947, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0562606779039827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8661730451339336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7442900932458127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.6384655521526374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8578310932422906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.5330102563503217, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.29269123988795376, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5202763427797947, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08644116612387458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2066245454151614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3488329448988883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0524766007996336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8820722394313645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0416834432028215, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.20842042270427052, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 0.3316818387163173, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5955760568799933, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382615682562768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6122904427052973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.016864919897196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7681933013915443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.507636124680519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8924572725879223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5849399434292128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4762460719145003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4538910948179515, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.32756753219574464, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.054083133179897214, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.35342017566200556, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4253412149458133, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2327262194329975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.7418145333722688, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.4156953264154346, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4040611914103392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.034968055395559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5916154826428186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.36161352387392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.111816727299024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3201567117225723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9873669112579915, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.8128156993407416, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -1.6856170239294275, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7132731114840866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1948819597241267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6361087670249645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0363559857935103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.2027199905336463, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.8128156993407416, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -3.370887546519719, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9510859753407968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2504205598403556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7529484124382035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.204873305929093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.435862349751316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.587828153455404, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -1.6856170239294275, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8921701358186153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.734303077674241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5916154826428186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.36161352387392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9443573316960274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.912534896287444, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.8128156993407416, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -1.6856170239294275, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09880844816460638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03296210945914191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.025668485204489944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8287151800721024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.2027199905336463, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.60183744835391, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7529484124382035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.199533523850457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.435862349751316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12649366917019278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4979569158164989, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.01045560308453597, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.4156953264154346, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13510384903751438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1948819597241267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.946513948365937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06740059036907975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.0423850185677797, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -4.413727029213224, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3278316428282485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7702327337254178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5916154826428186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516783615143194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.9466407695379075, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.8128156993407416, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.5055151564253073, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13510384903751438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32679114709419643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6969511987446797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1519747091212145, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.7825290227941764, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.90239976757449, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13510384903751438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1207865975876493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21335031186519693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.2027199905336463, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.5301208773604482, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.60183744835391, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4040611914103392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.042610512231024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2556355166775197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.7418145333722688, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -1.6856170239294275, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5995428317927671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7529484124382035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.199533523850457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.435862349751316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6485360637759084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2190764162017196, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.6261139692387998, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.01045560308453597, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.4156953264154346, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9714587334557071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2327262194329975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.128365946647377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7115242349690374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.800085379641631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.7418145333722688, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.4156953264154346, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.595962265100132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5916154826428186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.199533523850457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.435862349751316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5968747091163884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4979569158164989, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.01045560308453597, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.43217178837514636, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -1.6856170239294275, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5430060969489224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1948819597241267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.571718604478675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08562032419281995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.5928298677713906, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.60183744835391, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29839703348517965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.447547737360216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2434557703808702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2307917717084418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.435862349751316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4979569158164989, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.01045560308453597, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.8555669108688564, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -3.2522317608325295, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13510384903751438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2534644154422445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1948819597241267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.2027199905336463, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.6958567378285814, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.60183744835391, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7238582751755729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8759601682678815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2327262194329975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.36161352387392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0386762012856243, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.071759603790555, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.7418145333722688, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -2.705142798281771, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899140963119413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9172898938658096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.536404034039072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.673543176991243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.313252918877452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550660991676654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.8981294137157405, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899140963119413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9172898938658096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08948790084321567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.7385561538814862, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8550560796143292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4309933259491844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1845014522829131, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15948613936335154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3161268735608804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.2537148803468721, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9622898106202844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.536404034039072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.00302604299689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3594680591712007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7661267020301646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9976686965736058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.133115649415453, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0627809140427305, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05007501573742895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.408481669196926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2793867772298655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.619528563929518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.640634904180927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6718049180670387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7280535788654814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9872504140780713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5234461734126326, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.7722447461245681, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.373913966014328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09004348501936943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8796445444951713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550660991676654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.8981294137157405, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8483595270910945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899140963119413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7521245913116843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.536404034039072, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.621254344617025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3495244287104622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550660991676654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.092969339150676, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.2969132926041578, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.7131496383475653, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.589014222755611, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2493483384287103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.69621834146442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8302470808931814, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2594215211974804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899140963119413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.193141701691828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4840337973504794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.3036995006119385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.313252918877452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5645969306241163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.876447853993416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9172898938658096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.216168483760069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47367343066539747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.2845979037254365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4219009699905546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.7128903725121047, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.7256928908695931, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6705190640052363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.216168483760069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9828381431113744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.9230903301327535, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: -0.542073223145267, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.876447853993416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.216168483760069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0785050531452822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.408481669196926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.976507466111014, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6268650754624542, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3976214549759172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1483436186770406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.9942287834188495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39467959256417884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.622690303887381, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.0878283671810511, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3333795291669315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2872262754955148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6310555129023688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.3225672100512404, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5234461734126326, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.307791235415149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2540181926515817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.294660118683619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.7916909121843891, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5254409019317007, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0345153966320611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.876447853993416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.216168483760069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.408481669196926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03046911187932172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1612339508696905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4309933259491844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.4602894504047885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.010462493417043195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.041566507942183, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.1928050215091526, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5234461734126326, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6862086653342145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27029405515260657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.274777529715154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10969833029861031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.313252918877452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7550660991676654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -0.2554367022225311, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -1.0492560053804896, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.42347085085929115, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17967897982146286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.876447853993416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0658118300400847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.216168483760069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.408481669196926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3886512067482393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8748968577205867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.6101710103666032, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.876447853993416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7194116860532425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24975437324930563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -7.741166746799017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9628003286106912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026118849141159528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.108064244566436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4683252674344747, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.0355862342062343, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.5234461734126326, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.495870783159277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.572401509024367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.142293821023192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2712822356917433, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.092137206638491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.215990836002912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3548385070008468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14813893500268305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2270509290935516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47780676468665484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22963981482095397, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.7064866497253326, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.936063970278225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.93163795688492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.752954422932946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.425967136373965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.4811065931954159, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.1650015770393496, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4957042600447463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.465816675633321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24097483614227805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5824292411822016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02474647045102063, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.0583053240163345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09805778042337976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8672933615313614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.9598779892973163, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -1.0712497514434842, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 0.7225242211148057, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43030606700395024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8027336804687794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1657080363978276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5506392045711443, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.9237355113153889, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9630322483375493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21888581543210928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.590832185003225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2403466138603167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.067563734623929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.6185510675457886, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.3740079863781858, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.136103577645259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7759157509357051, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.4968196833174602, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47906111536629076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6560297142235152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7405874506726531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1035989212642376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
      - {id: 9, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8850438677155248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.123332440768109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35086553118947883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8020803636513625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0448940067052621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.092259322089228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.034575568741903595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5172273654200934, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 1.1448317801964385, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4565389886872881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8117783683909168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.294249255035284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6103321457252961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7741725104315007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5795198167083008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8117783683909168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15812317548888857, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5390721679872964, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.294249255035284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0661637615935717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9582539711963949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8386110336428914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5841478359045267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.44184457331439, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.8029823342350952, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.040746524640809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4565389886872881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.150494501768079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.4730103688461118, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.204298230299094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2960170321871569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.792703731827584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9273883183879337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1227800227355105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5263651225085376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8234751355382832, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.7231123206752361, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2848144297163262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.954135353667544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6103680186502861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.22112763799887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.41131180215879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04825113428347677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.9718524046776134, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.404720715896667, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4565389886872881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.289439924462914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8707562535405964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31867741279295037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7521130163061226, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.684542369397213, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 4.000105949710571, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.7237176314441984, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.56208947835029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6103680186502861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1227800227355105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05496119196158836, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 4.187309404206527, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.378702114753241, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
      - {innovation: 27, source: 3, target: 8, weight: -0.9210843851471648, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.581506787554579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.458083550043794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8841320015331728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6469694077193642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7795580199357106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2180860284920568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.372028995661496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: -0.4079955719613111, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 2.1751372474819406, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12437192392946622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04133665958295393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8847500116738964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6747975973011584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7795580199357106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8413576789868717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5263651225085376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.778546963842373, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20161103012531956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49944043153979273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6469694077193642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7238303383035927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.6487295293000193, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.778546963842373, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 2.1751372474819406, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9581551478793043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22676057919498604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.331323914847185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.954135353667544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6103680186502861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1958266162796707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7106982788057818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5263651225085376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 4.446368020050589, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.808915321234641, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sigmoid}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04504328778356892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5709320945136749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.06205958502132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.306432041044542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5263651225085376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5079363288367846, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 3.1424151200726946, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 0.5175452342672959, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11991182592306798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8600303388161543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6469694077193642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7795580199357106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.078263230623132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5079363288367846, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.778546963842373, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.772459940340099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32858180988103447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6103680186502861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8117783683909168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9560408575767594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.110228226914009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6096893190831787, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 0.7092518050255603, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.279791318850783, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: identity}
      - {id: 9, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5888856058213014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.294249255035284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4565389886872881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.979231294285189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3584006764126064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12102171036072631, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.3926945847153713, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: gaussian}
      - {id: 9, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04504328778356892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6849144293753975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4565389886872881, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9354614412454025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7589527513064382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08992094738452922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.599322567272097, enabled: true}
      - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
      - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
      - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
      - {innovation: 15, source: 9, target: 5, weight: 1.3108833783799099, enabled: true}
species:
  - id: 9
    best_fitness: 15.57449839962886
    last_improved: 68
    created: 34
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10010, 10011, 10012, 10013, 10014, 10016, 10075]
    representative:
      id: 9905
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4381303648897231, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5336774955236375, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9583238378138069, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9352301540244212, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12859947296397678, enabled: true}
  - id: 32
    best_fitness: 14.006428263548898
    last_improved: 86
    created: 63
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10037, 10047, 10049]
    representative:
      id: 9920
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 8, kind: hidden, activation: cosine}
        - {id: 9, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.870319898600818, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6500358094213051, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0986421664535366, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5595633193735061, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.7681933013915443, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.6521405229765205, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.751611174941858, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8578310932422906, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9479667155948699, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2886591425087444, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: 0.09214293851508776, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: -1.14472234546371, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -0.5202763427797947, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: -0.593130184074425, enabled: true}
  - id: 35
    best_fitness: 14.532007297161417
    last_improved: 96
    created: 64
    members: [10032, 10033, 10034, 10035, 10036, 10038, 10039, 10041, 10042, 10043, 10044, 10045, 10048, 10050]
    representative:
      id: 9943
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 8, kind: hidden, activation: sigmoid}
        - {id: 9, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13510384903751438, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.37934357080593295, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1948819597241267, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.640346989930796, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.457041767364132, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: 1.2027199905336463, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: -1.4010418158202258, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -1.6601405143143557, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: -2.60183744835391, enabled: true}
  - id: 42
    best_fitness: 10.685850130527932
    last_improved: 95
    created: 72
    members: [10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071]
    representative:
      id: 9951
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 8, kind: hidden, activation: sine}
        - {id: 9, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4463761029704801, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8899140963119413, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9172898938658096, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.536404034039072, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -5.673543176991243, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5141288878097193, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.313252918877452, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7550660991676654, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.165002135862258, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: -0.7693894355148286, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -0.8981294137157405, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: 0.46395877957251974, enabled: true}
  - id: 43
    best_fitness: 10.715609140378323
    last_improved: 94
    created: 81
    members: [10008, 10009, 10015, 10072, 10073, 10074, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10086, 10088, 10092, 10095, 10096, 10097, 10098]
    representative:
      id: 9973
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 8, kind: hidden, activation: sine}
        - {id: 9, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4279968857595344, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.23716743761442302, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1513845301164274, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.03600460471462402, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30813528203126284, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.1227800227355105, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.40266892808396704, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0748261750606534, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.355708414975607, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: 1.5944919007966034, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: -0.45156595210078077, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -0.06458670918032605, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: 1.4571206972089068, enabled: true}
  - id: 44
    best_fitness: 13.887306621985454
    last_improved: 98
    created: 82
    members: [10084, 10085, 10087, 10089, 10090, 10093, 10094, 10099]
    representative:
      id: 9982
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 8, kind: hidden, activation: sigmoid}
        - {id: 9, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8807043855319499, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.809510315113298, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3576178527338689, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.7041481706217145, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6469694077193642, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.5405058937519915, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0517066573327685, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5263651225085376, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.48659355597837217, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: 2.2411467531144793, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: 0.23867477023643802, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: 3.15674858005384, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: 1.6422590720372017, enabled: true}
  - id: 52
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10040, 10046]
    representative:
      id: 10040
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 8, kind: hidden, activation: identity}
        - {id: 9, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3278316428282485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.7521928034564125, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2079720958397178, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7702327337254178, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5916154826428186, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7516783615143194, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.845584754822127, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7398837720525915, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7712004497005314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.220455804447974, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: 2.9466407695379075, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: -0.8128156993407416, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -0.522790722859964, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: -2.5055151564253073, enabled: true}
  - id: 53
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10091]
    representative:
      id: 10091
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 8, kind: hidden, activation: sine}
        - {id: 9, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.581506787554579, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 5.458083550043794, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8841320015331728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.9457387621518087, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.188040193671977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6469694077193642, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.7795580199357106, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2180860284920568, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.372028995661496, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.9678115838983867, enabled: true}
        - {innovation: 12, source: 2, target: 8, weight: -1.2394787519917327, enabled: true}
        - {innovation: 13, source: 8, target: 5, weight: 1.5658222488150806, enabled: true}
        - {innovation: 14, source: 0, target: 9, weight: -0.4079955719613111, enabled: true}
        - {innovation: 15, source: 9, target: 5, weight: 2.1751372474819406, enabled: true}
champion:
  fitness: 15.57449839962886
  generation: 66
  genome:
    id: 6630
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
history:
  - [0, 5.06681827809692, 0.08207347920813693, 0.5397182620981152, 0, 89, 1, 6, 10, 0]
  - [1, 8.818292264717247, 0.30641495955010317, 1.2149675577355514, 0, 133, 1, 6, 10, 0]
  - [2, 8.818292264717247, 0.32536746562273033, 1.1631558811606781, 0, 200, 1, 6, 10, 0]
  - [3, 9.66729946396115, 0.9446655602807417, 2.007707905570091, 0, 324, 1, 6, 10, 0]
  - [4, 10.91240420411632, 1.3508040417554341, 1.9124012524443603, 0, 488, 1, 6, 10, 0]
  - [5, 10.91240420411632, 1.3986680168041423, 2.0908776255987807, 0, 500, 1, 6, 10, 0]
  - [6, 11.260535005989736, 1.5008433434543447, 2.2270107948500906, 0, 677, 1, 6, 10, 0]
  - [7, 11.260535005989736, 1.5117422606701671, 2.0488348866582973, 0, 700, 1, 6, 10, 0]
  - [8, 14.538615734001464, 1.8914047536232617, 2.57609367316317, 0, 810, 1, 6, 10, 0]
  - [9, 14.538615734001464, 2.0631606907931026, 2.4563701198546743, 0, 900, 2, 6, 10.01, 0.01]
  - [10, 14.538615734001464, 2.4425172783040945, 2.7214565368791432, 0, 1000, 1, 6, 10, 0]
  - [11, 14.538615734001464, 3.036187728471241, 3.0990098243346456, 0, 1100, 1, 6, 10, 0]
  - [12, 14.538615734001464, 2.7390635097458618, 2.997072003170716, 0, 1200, 1, 6, 10, 0]
  - [13, 14.538615734001464, 3.1121586620041057, 3.194384375206681, 0, 1300, 1, 6, 10, 0]
  - [14, 14.538615734001464, 2.539482087123442, 3.0564377301955106, 0, 1400, 1, 6, 10, 0]
  - [15, 14.538615734001464, 2.41880714614018, 2.8938404404542575, 0, 1500, 2, 6, 10, 0]
  - [16, 14.538615734001464, 2.656883481324647, 2.904493827121091, 0, 1600, 1, 6, 10, 0]
  - [17, 14.538615734001464, 2.468073115612815, 2.7945737383734874, 0, 1700, 2, 6, 10, 0]
  - [18, 14.538615734001464, 2.3124029367137338, 2.7287984037175366, 0, 1800, 1, 6, 10.01, 0.01]
  - [19, 14.538615734001464, 2.7036696689234856, 2.882408974320928, 0, 1900, 2, 6, 10.04, 0.04]
  - [20, 14.538615734001464, 2.497068794912377, 2.5217870501019215, 0, 2000, 2, 6, 10.14, 0.07]
  - [21, 14.538615734001464, 1.7059205898000809, 2.303882927346917, 0, 2100, 2, 6, 10.12, 0.06]
  - [22, 14.538615734001464, 1.961210457830437, 2.1900736343495724, 0, 2200, 2, 6, 10.2, 0.1]
  - [23, 14.538615734001464, 2.201083835614545, 2.511714767313656, 0, 2300, 2, 6, 11.38, 0.69]
  - [24, 14.538615734001464, 2.254484444179495, 2.4154687671439756, 0, 2400, 2, 6, 11.1, 0.55]
  - [25, 14.538615734001464, 2.177089668709048, 2.7646088926211627, 0, 2500, 2, 6, 11.2, 0.6]
  - [26, 14.538615734001464, 2.201960417465572, 2.6297249667149454, 0, 2600, 2, 6, 11.32, 0.66]
  - [27, 14.538615734001464, 1.560496429405443, 2.129322838627215, 0, 2700, 2, 6, 10.77, 0.39]
  - [28, 14.538615734001464, 2.022791559571367, 2.5916490369815985, 0, 2800, 2, 6, 12.17, 1.27]
  - [29, 14.538615734001464, 2.2680167155747433, 2.4848658848788863, 0, 2900, 2, 6, 12.54, 1.61]
  - [30, 14.538615734001464, 2.0188300302639566, 2.401491418636918, 0, 3000, 2, 6, 12.7, 1.53]
  - [31, 14.538615734001464, 2.643910095212704, 3.0185745405676325, 0, 3100, 2, 6, 12.41, 1.28]
  - [32, 14.538615734001464, 2.5089324335830425, 2.752814777189746, 0, 3200, 3, 6, 11.97, 0.99]
  - [33, 14.538615734001464, 2.202146685611919, 2.8500947080211922, 0, 3333, 3, 6, 11.76, 0.88]
  - [34, 14.538615734001464, 2.4341543349252985, 3.158335682877743, 0, 3448, 2, 6, 11.4, 0.7]
  - [35, 14.538615734001464, 1.8631577773590715, 2.6405627484806975, 0, 3500, 2, 6, 11.93, 0.97]
  - [36, 15.144938550482161, 2.308045132695286, 3.0914379717839955, 0, 3605, 2, 6, 11.42, 0.71]
  - [37, 15.144938550482161, 1.8354222754554623, 2.4310392399262253, 0, 3700, 2, 6, 11.38, 0.69]
  - [38, 15.144938550482161, 1.6710137546528625, 2.3040790303754966, 0, 3800, 3, 6, 11.54, 0.77]
  - [39, 15.144938550482161, 1.869691407150568, 2.387584774605659, 0, 3900, 2, 6, 12, 1]
  - [40, 15.144938550482161, 1.967185960427964, 2.742494537889513, 0, 4000, 3, 6, 11.68, 0.84]
  - [41, 15.144938550482161, 2.077256090654036, 2.876436593270276, 0, 4100, 4, 6, 12.36, 1.18]
  - [42, 15.144938550482161, 2.050138391505401, 3.1761559898273655, 0, 4200, 5, 6, 12.26, 1.13]
  - [43, 15.144938550482161, 2.278768068883593, 3.083871978374007, 0, 4300, 3, 6, 12.52, 1.26]
  - [44, 15.144938550482161, 2.215339797159117, 3.014931900369642, 0, 4400, 4, 6, 11.82, 0.91]
  - [45, 15.144938550482161, 2.4838547898042966, 3.3722302007571314, 0, 4500, 5, 6, 12.18, 1.09]
  - [46, 15.144938550482161, 2.727110257791385, 3.2676196970876275, 0, 4600, 3, 6, 11.68, 0.84]
  - [47, 15.144938550482161, 2.2794319087836166, 3.2387603676002596, 0, 4700, 7, 6, 12.34, 1.17]
  - [48, 15.144938550482161, 2.2758404780151533, 3.022539056391135, 0, 4800, 5, 6, 13.22, 1.61]
  - [49, 15.144938550482161, 2.5867506315537487, 3.094360103450096, 0, 4900, 6, 6, 13.26, 1.63]
  - [50, 15.144938550482161, 2.499289931754042, 2.920193612769993, 0, 5075, 7, 6, 12.94, 1.47]
  - [51, 15.144938550482161, 2.469128957021105, 2.8782689295091433, 0, 5135, 5, 6, 13.32, 1.66]
  - [52, 15.144938550482161, 2.5411904358577404, 2.9314214099670224, 0, 5223, 9, 6, 13, 1.5]
  - [53, 15.144938550482161, 2.142751200118232, 2.6273321350626824, 0, 5320, 9, 6, 13.16, 1.58]
  - [54, 15.144938550482161, 2.411128643596306, 2.6641778346076466, 0, 5414, 6, 6, 13.4, 1.7]
  - [55, 15.144938550482161, 2.4782760520992184, 2.899287994362792, 0, 5525, 6, 6, 13.12, 1.56]
  - [56, 15.144938550482161, 2.695657079778936, 2.9393436227216525, 0, 5617, 6, 6, 12.96, 1.48]
  - [57, 15.144938550482161, 2.458275108027439, 3.0146786901976688, 0, 5710, 5, 6, 12.56, 1.28]
  - [58, 15.144938550482161, 2.9647218007171863, 3.0944332152946097, 0, 5800, 5, 6, 13.24, 1.62]
  - [59, 15.144938550482161, 3.159413988033859, 3.159901976260639, 0, 5900, 5, 6, 12.96, 1.48]
  - [60, 15.144938550482161, 1.8754403550605034, 2.9526039458251843, 0, 6000, 4, 6, 11.92, 0.96]
  - [61, 15.144938550482161, 2.8172166154792517, 2.9732194303171724, 0, 6135, 3, 6, 12.22, 1.1]
  - [62, 15.144938550482161, 2.610304977956604, 3.3527180581449274, 0, 6250, 2, 6, 11.1, 0.52]
  - [63, 15.144938550482161, 2.4207011232333575, 3.38183656014842, 0, 6351, 5, 6, 10.97, 0.48]
  - [64, 15.144938550482161, 2.536890862440361, 3.2674648842633136, 0, 6424, 5, 6, 12.43, 1.21]
  - [65, 15.144938550482161, 2.2957136308589976, 2.705231541428596, 0, 6531, 5, 6, 12.6, 1.3]
  - [66, 15.57449839962886, 3.365676902995868, 4.077289934514683, 0, 6630, 5, 6, 11.52, 0.76]
  - [67, 15.57449839962886, 2.7392672891284717, 3.3766583825418732, 0, 6732, 5, 6, 12.4, 1.2]
  - [68, 15.57449839962886, 2.676736742314127, 3.1425707928689763, 0, 6822, 6, 6, 12.08, 1.04]
  - [69, 15.57449839962886, 2.304634765648449, 2.818971392729261, 0, 6900, 5, 6, 12.84, 1.42]
  - [70, 15.57449839962886, 2.2880709736131424, 2.8909533375647247, 0, 7000, 5, 6, 12.24, 1.12]
  - [71, 15.57449839962886, 2.6896703900897254, 3.1556886019608354, 0, 7100, 6, 6, 12.6, 1.3]
  - [72, 15.57449839962886, 2.3294653493018034, 3.06620085948237, 0, 7200, 5, 6, 12, 1]
  - [73, 15.57449839962886, 2.12665210014457, 2.9960764257194565, 0, 7300, 5, 6, 12.04, 1.02]
  - [74, 15.57449839962886, 2.2512689240211903, 2.942942491745761, 0, 7400, 5, 6, 11.92, 0.96]
  - [75, 15.57449839962886, 2.559696731584757, 3.170203647624626, 0, 7500, 5, 6, 12.12, 1.06]
  - [76, 15.57449839962886, 2.536124398885856, 3.198863129013538, 0, 7600, 5, 6, 12.28, 1.14]
  - [77, 15.57449839962886, 2.9302974794900747, 3.6514128573708784, 0, 7700, 5, 6, 12.4, 1.2]
  - [78, 15.57449839962886, 2.522030749345513, 3.4353885846077756, 0, 7800, 5, 6, 12.4, 1.2]
  - [79, 15.57449839962886, 2.669144731311402, 3.5037615158873856, 0, 7900, 5, 6, 12.52, 1.26]
  - [80, 15.57449839962886, 2.240347010162618, 3.073934898347537, 0, 8000, 5, 6, 12.44, 1.22]
  - [81, 15.57449839962886, 2.0384560416120077, 3.0650753416280447, 0, 8100, 6, 6, 12.6, 1.3]
  - [82, 15.57449839962886, 2.787689310165442, 3.4810188030225135, 0, 8200, 6, 6, 12.72, 1.36]
  - [83, 15.57449839962886, 2.4699728223962243, 3.085475577985811, 0, 8300, 7, 6, 13.04, 1.52]
  - [84, 15.57449839962886, 2.3264895652734188, 3.289030812197464, 0, 8400, 6, 6, 12.16, 1.08]
  - [85, 15.57449839962886, 2.680997733516278, 3.5105399753874487, 0, 8500, 6, 6, 13.33, 1.67]
  - [86, 15.57449839962886, 3.161123276911957, 4.0036940651844155, 0, 8600, 7, 6, 13.64, 1.82]
  - [87, 15.57449839962886, 3.0464902803541674, 3.636418406479159, 0, 8700, 6, 6, 13.32, 1.66]
  - [88, 15.57449839962886, 3.1953410021010735, 4.0262056242304505, 0, 8800, 8, 6, 13.72, 1.86]
  - [89, 15.57449839962886, 3.318770347544238, 3.9921092683519572, 0, 8900, 6, 6, 13.2, 1.6]
  - [90, 15.57449839962886, 2.8721304413447375, 3.8514347384760415, 0, 9000, 6, 6, 13.2, 1.6]
  - [91, 15.57449839962886, 2.785373820121423, 3.7517381374559124, 0, 9100, 6, 6, 13.16, 1.58]
  - [92, 15.57449839962886, 2.261732376940822, 3.4863817345814505, 0, 9200, 6, 6, 13.4, 1.7]
  - [93, 15.57449839962886, 2.8968478600513987, 3.687273858646104, 0, 9300, 6, 6, 13.4, 1.7]
  - [94, 15.57449839962886, 3.343023924593605, 3.9482293210948614, 0, 9400, 6, 6, 13.32, 1.66]
  - [95, 15.57449839962886, 3.244059111872491, 3.866365977682501, 0, 9500, 7, 6, 13.28, 1.64]
  - [96, 15.57449839962886, 2.94602212054683, 3.921627709416591, 0, 9600, 6, 6, 13.49, 1.74]
  - [97, 15.57449839962886, 2.628290639903138, 4.113716355847639, 0, 9700, 6, 6, 13.43, 1.71]
  - [98, 15.57449839962886, 3.0902295683153356, 4.107443958363106, 0, 9800, 7, 6, 13.44, 1.72]
  - [99, 15.57449839962886, 3.1793537392020697, 3.969458027339254, 0, 9900, 7, 6, 13.4, 1.7]
# checksum 90a5d421b9d54275
