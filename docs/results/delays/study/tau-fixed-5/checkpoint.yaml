taugait_checkpoint: 1
generation: 47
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

rng: 13656265938688995814 18280719508896020954 18005241228754366736 16397841414815694358 14011422494743310279 5215428616608284437 3114335079508506418 13590343421847741532 8108908046022715857 8648214939672080453 11270547372977446424 16733015515734250419 6415446999346407 11040091608577795438 14997808180618329479 8252503144134748246 5217409443330325940 15502312176895538056 8914588429634245043 12040067011886468700 7077858164658326670 6383266954141985070 7893072599489922826 16762319246636291193 7408622735132892548 18348083582544742241 16477695289387146856 5888156783093890790 5512763414095733711 3056832542151253905 8017018549343746376 2702071198816674825 1151739476223213493 1558201365302003671 15263556705327319092 2534505998396146084 8130355072236530853 4543497063280286210 2598173350206461219 9028758071353416957 8553118326831903492 16665871031253824412 2098105199579492090 14842266673917689559 12480559786546838853 6577429091575664669 7884693919446483283 11679282728546462536 10104222236966822864 10370112104586408847 2953688876143897480 8300433139048864443 15749426861647186534 13202923204050842678 7567279625254900785 7603891855769671618 1593263358646178555 13773191062824476032 4204411520286257992 5719191941787019686 460725008919979575 6992237218076105016 12657162619787413359 6432181756741728241 4752004817554555879 6534437513447688331 1185581581737924242 3750545659586659499 9199648512712085731 1955064103161199436 8774909929339839909 17828983954964604012 703987763473056159 15885661289844731801 13418878531661235886 15590346931823243229 10564791576410635706 11054245557877842462 16892832207980317804 12559766628979198490 7858981210339373593 16668938359841825390 376552586667943822 904517246513277741 17280367781866527418 8382062036381910832 17329817738175898238 10233199776854886835 12099310052077410257 16818734332173040298 9163785795282531526 11103105964060244756 14409770722920887357 11607894048057079360 11817216792109248710 9447986236240907242 13730054828020694067 11623253279856839722 15921243230104881563 13921266512831662321 327722617453901500 13998070602929578837 2659891362065372909 2886859528979805072 8986556937873646846 3512615352752878226 10295833028664810802 2146639643852645918 261252819517713215 9991662972863579064 6627499454102093405 10932325114735598206 11856704588676587374 6260413031805792095 7612214761377967990 14131536673713998121 8594092750918064030 7720835927656440557 10563960021815673246 11312724475258944463 8027966586090865262 3935963026573145837 6433484416514606435 16973035690600291750 17939002674627010184 8355854993825738841 2649276591809326555 13417665833490981544 4843475887130145811 9975361811096221741 9491085147960586422 7282434979193947966 17946998455988418913 12641125599355605287 7803548399531339538 12469260758496471032 14362990637801506203 1270271693765007338 1164509313716441393 3831155926135383691 18203159755601177000 13958343330048082625 16869926035789413572 16819248051686823760 6893394928813260933 16148207197549772701 5092211184078637964 5404619950772631843 3048576230071944743 5617615221588064680 2638282349068717738 7326798910121225865 17968275485478058188 16082970820280261134 9146705338298172783 7183425637355286200 10742983892205498254 16360448897687011932 2099207371486759740 13568834589826210829 9540358069695181761 2408279876757933723 18166335487927488708 18314851330160042705 2404534175755898372 3147124430378904175 9731274486158680787 5895461321269712615 4428127989252860656 13580412590107785781 7038583763378758017 7910010591319481469 14563002512722075236 8650927713756289711 5022738032999730123 7427453021198960759 1534951806542627033 16872038067927771586 7284327674052314369 6170262752675153261 16101824026303699238 14765662407692383516 17988435572319333605 6287365950302726262 3362048812436809778 15416588385796312937 5605027112954249857 18104524818337375978 12045252437650301275 13401532214917236648 5837311842845632840 15247825978111168255 13933133891157826438 5807080274919844910 3567628899119036942 9550813742131214637 14787011938706439051 6050647094728103629 11731895724591399575 14183842905463737149 15756178381037562139 11490788841455634837 18377796672136675912 7025892144236646126 16973112706688541310 1210164764060680992 11306436314232820251 17746525130044433875 2502549268083863355 10553374102127937424 17211868780637974193 10091839530902661891 11879274035711871884 756105369819184159 15183577787970841095 11014433757347615134 13834499403423901580 16972589219768166857 12674841556853780542 7871859587018499089 15724933145596898666 16465836799777371285 5751599903777833110 12768316923199296184 1379293181310058384 9699815140571548910 6534598059387266082 2760141970706169750 4340784554043130714 14566067416337838900 6000036432245541065 14235450098455935941 16461987364896267914 6083927998575211720 15604505567817822615 2988878992875518523 432694585028008239 14931960577385768322 13206335763719966001 1407376291253131247 7631090294252248487 13560621064853172282 14209787678155606287 4648384592893093519 5746082016667470513 10986023357674972185 6994119356946004734 4969322713003836142 10963678839526220043 8935702474879108585 14249743635841038356 3993803689426671747 13016157993248580363 9223643302661472993 2542042458842203959 16603408136088346494 1638054048864995838 15941331463657782904 4688741663204449726 12042129661094410510 14581048504047983282 14605521630078602461 12228492472723258398 9553405762189545797 15916098189139872520 710067376430624190 4380493069261138981 14439554090830916620 8982838111252509338 5986044474365988088 11592875673733203458 15212161562106278594 2691536923846996489 15692812358762539627 14953838546662401166 9033631658526914571 10475652054275138234 4313811599912617493 11487815170418262628 15575210740217298961 10818172545198649239 15258206489507315880 9698994711536646741 10003722644219111308 2681409010847159058 11432792792035936368 7451502546578837427 17936713927480370374 6481285363027012416 9829276732165364257 16107499356848775320 14170379152217865571 585309853352341376 6842803732997540672 9872599937925348234 9881625492891320037 3062164425830260570 16638011102934414813 13470668174458871981 16574503045381375820 11559851868016267867 6950116779133342206 3368232716678081743 1766851168121865264 9678650360216244599 17145147277938916272 16747320593236106503 4724146626192115830 15861673436177352036 12016274453724152140 13683758228218198047 5791555923752752715 98
next_genome_id: 4800
next_species_id: 66
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 6, 25]]
  splits: [[0, 6, 11], [2, 5, 9], [4, 8, 10]]
genomes:
  - id: 4700
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4701
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0430723069720742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4171688371821478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.826350930596292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06247805357417041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9876417663430508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4413905518505724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248331204982707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3919624632355452, enabled: true}
  - id: 4702
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9252931118414227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6575568740461145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.021866386036725804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04845191128633275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14430978615203593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06008863970797096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41455069247359133, enabled: true}
  - id: 4703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0575054492710294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6283571427132464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6724294082235396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06008863970797096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0138613436261967, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5393846317906976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3967172066858409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3858373702160605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4704
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9553543988047158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6307493670070701, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02898179837147169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6129977701565913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4705
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.172879315947093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3068135955721554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0019083297731730675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4142253582719553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3546866734870275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1971563437804629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19282286258310405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6321373751968582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.055317953505557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7462003551800889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4706
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4406059214689573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2875801216090566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8420579280323925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1300546820166084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.826350930596292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9187346979095632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4250109657427603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0949395773404699, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42372163354275966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4707
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.288445346704168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.92826389541297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5067488951532835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39817429281796346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4708
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3178451014523005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5967126618693923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2119683056712174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8966887254514395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8894774029091796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48608145898434385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2076341897937894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248331204982707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9740858066463265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2432391136951781, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5581026577282309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.97534557458473, enabled: true}
  - id: 4710
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7535957242968123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.725724820442847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8282417764387502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5596720038327387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12665421454093295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6170721949443874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6436609033797192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3640208698885135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4711
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0802364125954722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.742094569614136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6306062842406357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4814718468572025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6097196410810977, enabled: true}
  - id: 4712
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7744070091376862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5329448520549913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7271679880571468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.826350930596292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8237380159901552, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16822359799677483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.985956632329743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2563199854234697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32773620655460906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36741374865480975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4713
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9237309081398668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.127026339513644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6169396473754307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.826350930596292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06008863970797096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46249939492852554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4250109657427603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8157548970723438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2781903297478765, enabled: true}
  - id: 4714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.084867890158971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3988345361418797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6857425729016146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5388288036246953, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4755643230973967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8157548970723438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.829073484607442, enabled: true}
  - id: 4715
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2971636326728606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3984282734436685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6616402397550978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09351527808048221, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5618359335247936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06008863970797096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5393846317906976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2488035911206428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8739784304808782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3016865751437172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4716
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.797979924999988, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8201414235288405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07286609488008833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9326962316036915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05224436354594046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2270754344375558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9577594663277618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13252568512686197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4717
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9426859009380522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4829209148484838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4524790656022805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48608145898434385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2353370328563609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4627636169526962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5468371927994687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248331204982707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 4718
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9424097315541444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.140441770895151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49709966632392094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4276969551530403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4795810582016687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11954753542255811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.344117714278366, enabled: true}
  - id: 4719
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.578958829813836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.14949447525759, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20677521165228385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7037409024414731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12665421454093295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.617270419185067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4720
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4181881489771007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05074497917040105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8070352915273296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8803294014327471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19578499566962343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28784286780033064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9321022668675537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5393846317906976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.315241396212066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6451958445452265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.838221924135609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.292821565112852, enabled: true}
  - id: 4721
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6171933403724692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8293751697434555, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.060451997005732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07372862794855584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.564843813506126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5979253713186801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7698249214733743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.635813966819399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9590336578124092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5365298982701858, enabled: true}
  - id: 4722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3652385794248471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1441883684217318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8499370020564785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14855323153492705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8256352959860174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9190265847797545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4250109657427603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4723
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1852315605351875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9426859009380522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061966958019407714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4044211704838491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35114633394099304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1133845053435865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4862876375609315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48608145898434385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9876417663430508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8023250121987542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2377094358702572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248331204982707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4724
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0438968179046107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1359123437173382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3595894477353605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.775517135149034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4245839921426413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18133166435367387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3019034490366759, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8136664751444127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.016256921752962394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5449072712366985, enabled: true}
  - id: 4725
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.60455724881441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8337444200068128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2217430874558444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6864040031147238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12665421454093295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20008225528017576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31948116751452715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2673689369598323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4726
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21185471139867773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5897949552891562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.061966958019407714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6943872364674069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6360543743609657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5765583578534217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1133845053435865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9876417663430508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9499592816813927, enabled: true}
  - id: 4727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6805117809928838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1879494876408154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4524790656022805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5315413098604619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1133845053435865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4566648904807292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.219997156502635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9876417663430508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7112201858624694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21634208215843892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4728
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2431562011887412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5850077216267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08318060172553257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.769785805937307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0826852957045654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11469728413403257, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9434652828285206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28465621424463483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.477310187012708, enabled: true}
  - id: 4729
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.689939005033627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9685931419309061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34827229998755094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36953985204715045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.282544134958557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9013567485549303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5204587280530844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
  - id: 4730
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2132061871067803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5288152434518241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20289808401161818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.71162016773089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38545585300543994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2565267738763509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.094073597507424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.265206428503254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04204767096368586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.15140661408172673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1437053225916993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8077774158758055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8157548970723438, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7686491486444105, enabled: true}
  - id: 4731
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2161408690777832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228437287978346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4250109657427603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09240895134579497, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7039065931221393, enabled: true}
  - id: 4732
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.453299174313046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327571564169507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039674150713185974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7471768969061046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7445589787981227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20122994237283776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4733
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8805280346110336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7678641894787301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5761201324304726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9262450340599309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30419393231667896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2570737404467758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37887919236446777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47415721157315754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2833933538374778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5638325805327942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4734
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.453299174313046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327571564169507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46952148708086616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16422310877694546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.112163672484719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.600418174630858, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2244923591489765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.310003417794245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8689210582858371, enabled: true}
  - id: 4735
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22966662799726983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.483785843991618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.385376774093786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722052878649846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2067027353977685, enabled: true}
  - id: 4736
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7678641894787301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628905292914715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.101767843748852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3021797959473618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4648737952006904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.047879791880729106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23413294153760406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9264542067784672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1794391266570044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9756961787103604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4737
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4952274811136246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12388446014396229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05163220922416101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11513051759470816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4738
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.661718177148048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628905292914715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7021047908048623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3021797959473618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4309830177150252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31957793481842467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3132835143340016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4125179480762917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.912887160332318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3242887813224087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22136182710040586, enabled: true}
  - id: 4739
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.609994212354245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9262450340599309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5514813885120174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2326028922156003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13956681713280067, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27242408782959626, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.716190134009054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8688336427606079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2067027353977685, enabled: true}
  - id: 4740
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3626225330519492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21147213062789932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3137526193635677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2706893739086088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1325611782476637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02609357718297295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2087387218319217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6912773862097785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2067027353977685, enabled: true}
  - id: 4741
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.772381042534444, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.772087076027472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12355184209839552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8129928514183733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11716084473560884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8799611507604995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.036061369221414785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1504311872092026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4742
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0291416534277733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327571564169507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9262450340599309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039674150713185974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.580799999561515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24448768281385555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9387219310824726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4743
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6426737434796534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7004361788900355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8384027852568186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5956523668344208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4309830177150252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31957793481842467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3867778935095693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5866112728755402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6912008909252717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3135667108435873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4744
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7678641894787301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.131093166450235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.186562475747158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2570737404467758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1483994789608816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9264542067784672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8469671273897025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47063308397510734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.111119666415432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31681926839848196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.861723150905839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4745
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8818970451000774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39780199657905646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.529547973353361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9262450340599309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5362476126895023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4721519468360377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7397003427868243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5835718218718362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2067027353977685, enabled: true}
  - id: 4746
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5830299987344856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628905292914715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27591423970153867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9614508942169231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0386524484152395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4747
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1537224179254975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4135185013032552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327571564169507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.067839564901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1075653414984057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7445589787981227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.060200135463325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8023431558738284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9716806748155311, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38649263970022185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20122994237283776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6444598750068207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16485685653049054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.186562475747158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5651591784948933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4291189639370518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1561293710528151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7182092875946674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7445589787981227, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17541108352816537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6327252775862426, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.815159032933214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4168762401302226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4749
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6859843228343807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4989557088365282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.855158689392284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.027166435818413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.039674150713185974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6845942310532787, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2478427161542693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11716084473560884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27385297615683646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16310554967279306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4750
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3353965165412083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21170246220447922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0379102511351963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.083089276897572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7471768969061046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9673054405947048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7510454090822902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.527594637721709, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14373516512703444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2963329023756324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21373647648724292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6972759662072767, enabled: true}
  - id: 4751
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.833720286016358, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2948551712578351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6877583900383111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5531266184870364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.113555230318545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4752
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7678641894787301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0473543727087953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.557341422104577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.186562475747158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5379009334154217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8972944708238368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37887919236446777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3961698648433055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8004855549095358, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.861723150905839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7839685877953824, enabled: true}
  - id: 4753
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.661718177148048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2376884793166234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7021047908048623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4524109257136626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4309830177150252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31957793481842467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26629754740060063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.216425767099929, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4104568139881204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25011111524347673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.661718177148048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06754693374198428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3139462049759367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3021797959473618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43639247098381145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8467079449343567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11716084473560884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1595290541835581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.198731455369073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21148345855968087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8988027356107126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2002596853521832, enabled: true}
  - id: 4755
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5159422187735532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.661718177148048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4628905292914715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7021047908048623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3021797959473618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5007598834572419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31957793481842467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4271419600061725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.35994918886926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9837533743598492, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4756
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17097997066793968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.633772917513764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7959524492661003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7344945689567642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2295623563774223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5219310979545051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39325096599016474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.358191063647445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5654049686586342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5549969200951717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.6245357032323415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6686061641844635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.482456153852592, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9788339791733545, enabled: true}
  - id: 4757
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37430214325547806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4758
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.520785368400059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9942170915332533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5067008057683042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8301707133575547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9575539066479091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8989480834101244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.093153807949999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.632084599049183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6724571680824503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6360557542441638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4222651450750603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4759
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7602275666200535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18497342460952218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5216725679983547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9676891468232787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008938697190137401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22834276570765466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4760
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37430214325547806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.264469412082344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3037245265939925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22241217794801824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7831738492436806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08360017677413281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3078259928610363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4761
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5047652875092636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8675962315388437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.896307537079057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8301707133575547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008938697190137401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2049728524225591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8365304014913146, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4762
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4783185785919057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5904860630703705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4763
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1812548870320083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.520297054830114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5216725679983547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.857320022303093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24489627571646433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7801447945268708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05120030721167396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024792123288992496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4764
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1812548870320083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4027940387230582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381594959401772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0640454981606164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08767114455814651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11868864462455889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.300351046902694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1664838064250303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6987177880701279, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0256707717191547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5390832542199411, enabled: true}
  - id: 4765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7679556049058407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29272407137257717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04853422812607877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.854030990073776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8547836106675687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.633102127577329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.365788014344919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26448548320396176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.093153807949999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4865104406273328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5689969561182664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4766
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0174378570914873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20008647895352516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1141075601330719, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5368361473362137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5553231326057035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4767
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1812548870320083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9999908619939413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0831923240284063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5216725679983547, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7801447945268708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.549132518289488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.648625659484735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22834276570765466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4026485042966592, enabled: true}
  - id: 4768
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30215234991204076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37430214325547806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6542371197836259, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9375671984899728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1963907951521358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4769
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011290233106250325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.013148884460930432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22547953008597066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7883485803266397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8301707133575547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8188054668494225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8229310389596924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7645695083650508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4770
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7806065503224573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.578897497489336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.029262824093970075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8301707133575547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2007089396017031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.093153807949999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5249647216432287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3855964122655007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5552033099352194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5055855212204072, enabled: true}
  - id: 4771
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8259432201415795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37430214325547806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.41016208271736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3291649549554476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2447155676867816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6660246293586962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4131236715311464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3896298130759557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4303428891469227, enabled: true}
  - id: 4772
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1812548870320083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094753078234024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5753991965823431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13084593295785601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7825738603483936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9895777653374668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3204113160988614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051743799939469204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7801447945268708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41820030285586657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4953061579224135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.113804691394134, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7326650268757793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4748657005570698, enabled: true}
  - id: 4773
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18393684856034737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.200788881813183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4299104335423722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2664825829149198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2647965884412011, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4466807269687654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2389287638137367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9645043122702258, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4774
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9049619351260203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136755607442796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.885628592249291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38024741136713364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1638114465141927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6244316048360945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8380747484032879, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.939695660829205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7953335431325759, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34688087237215126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5696520049794678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0024363217712953, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.522742640732351, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3798520869182518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 4775
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4530785097373545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36221806594895734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16684651934722067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0759225927907012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46269648566556565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.439062256231467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3707187179453087, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3634571630734909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9731120073736239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1594621844704185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9739659611318733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.016970502245419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.129144098645349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8479475733779993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.827645273338184, enabled: true}
  - id: 4776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5131024021971533, enabled: true}
  - id: 4777
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9001928916802091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17468381498614632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.750958699321391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7108001044702743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3856425908076041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20271249144318151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.687975077399589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46576197218773846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.249396127279227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0239204240790105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5280648444587571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40536435363640444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9479565187819485, enabled: true}
  - id: 4778
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5814712246657388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12201103966301627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.649397208591429, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1062569936760431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23657235138626231, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3285833465434698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21578243624088222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11464612870848029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1635117740200575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5269515446151958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8863558558041073, enabled: true}
  - id: 4779
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17468381498614632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.750958699321391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8390339258049245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.509868956172438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8739822944485485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15832084588661333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11466002640277889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0668689490509577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46576197218773846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4780
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7390700788113962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011039000886808648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7605142350072025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6545631500015904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9734728228054034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4781
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.310778165430346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7668487777017927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027335019992917986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.361738850177836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6220221992384098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4844431351437695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.085146188584829, enabled: true}
  - id: 4782
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11344874063036992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17468381498614632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0165688512825675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8390339258049245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.509868956172438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027335019992917986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582926399267577, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7810463263297853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.984323804654458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2056268676525208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4783
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0944659496434321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9698035031398555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8163416990811074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5451337546602739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6654876447368698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3285833465434698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18939448872681947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.113303335020016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49144598354728886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.150786895121273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.344287152236985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16786106206941823, enabled: true}
  - id: 4784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8310222452842049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2157184696418624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.171978027142688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04909377536387566, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6451617883882226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9788376359275668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.031023239855783, enabled: true}
  - id: 4785
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5933796640892597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47531446419756984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0339608470378474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5127898767540375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5813890687985103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7500715874250073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5415102699441323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3004276163537671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7409406306170244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.285419813886606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2173130054324688, enabled: true}
  - id: 4786
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.637030164914929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7882333710769553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1085653934653523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7209387537965175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3622679599403917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3853788418088695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027335019992917986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2383319312259233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7500715874250073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2752120659100369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5271200329894272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020401557743415566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.699404229271803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4787
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5814712246657388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22290877318278557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4936964545950505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14605197328346853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20271249144318151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07245031931193263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.32345541326293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21578243624088222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4418551168306966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03214996944141735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0239204240790105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5280648444587571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7013627738996895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4788
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2531284001302907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4630280627525616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2108272125490036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20271249144318151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20703803913799346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21578243624088222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.82908736703256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5543704294011842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.919163693313865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6880364646453756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0822242376526563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6723062817791121, enabled: true}
  - id: 4789
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.734818927656166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3691789432596896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25171914322503414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07097362151545195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.3286059932788836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.553934098601393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38778679547064443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.105664951954985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.222898299310591, enabled: true}
  - id: 4790
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17468381498614632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.750958699321391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8390339258049245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.509868956172438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20590920250403855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4343957809697543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7420815750566341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.324057452117804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22210482556150857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8139277481832491, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3819636010523454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.337054818961964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0616723662200716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.618944250193746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4791
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4088789302443399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5753519911626517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30490603638042646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.650912231996077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7867281780697353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08491390926404291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48705039157746366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6704416260465818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.635359575051, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6254812793367572, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04909377536387566, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2536725385998695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365916377541296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9734728228054034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1427946705203111, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4792
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1289605561480434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7869367803866772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7867281780697353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.027335019992917986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41835888492365914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7489072876216911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04909377536387566, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.804736797867682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4390848105233114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.105664951954985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4793
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47531446419756984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.838724207266028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433803721777784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8775871524870058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0670646335738967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.452746462389596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.573014480682307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1715195238411389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38778679547064443, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2110412374490125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2173130054324688, enabled: true}
  - id: 4794
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8134321283701427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45690056261407413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40325767003806967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20271249144318151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14518593669842783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44433928891480406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1676036619457877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.573014480682307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30220046836298303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5345758314887241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.64608710133573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2173130054324688, enabled: true}
  - id: 4795
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22750311822558483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7347980162881247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2344553993621371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04744867702762953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.023746107265364802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7388982320118109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4655991493628457, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17631266960294711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05988506052881354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12404314582700016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0768034608195545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49144598354728886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.105664951954985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49854842678005107, enabled: true}
  - id: 4796
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8767941861535304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4081280824322437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.509868956172438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5082028217335453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48705039157746366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7765338278789515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46576197218773846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5141915644708979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7973630242862036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8452446342357418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152002236803385, enabled: true}
  - id: 4797
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9862270969363245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12201103966301627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1030942404016102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6018822925024512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17648514251293745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6654876447368698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3142821720581409, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3285833465434698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3410905501246362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9687709224035328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.113303335020016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19846470017668955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49144598354728886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7763178530711554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5727275419992244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16786106206941823, enabled: true}
  - id: 4798
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6205352775476296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2773896860967019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2858249576989381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9275422756541507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4959448327100828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3791393330646817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07499189749061674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5096392559576267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11464612870848029, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4499766099834588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5280648444587571, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40536435363640444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5131024021971533, enabled: true}
  - id: 4799
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8665671951785392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5713830181463715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8798745169483813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4334553756707412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6075459332394194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2601520015803805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497116919849768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7104123654152759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9598497136901001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37001790910989873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3446433572607415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.113303335020016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07903125761973051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24312843020075928, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16786106206941823, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 14
    created: 0
    members: [4700, 4701, 4702, 4703, 4704, 4706, 4707, 4708, 4709, 4710, 4711, 4712, 4713, 4714, 4715, 4717, 4718, 4719, 4720, 4721, 4722, 4723, 4724, 4726, 4727, 4728, 4729, 4731, 4776, 4779, 4780, 4796, 4798]
    representative:
      id: 4612
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.12671940494597966, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1758332889764462, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22344503786710435, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2505967603906618, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.772720871130445, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.579276101671621, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.3344874925545285, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1842453292549289, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.166993724692062, enabled: true}
  - id: 32
    best_fitness: 10
    last_improved: 41
    created: 17
    members: [4732, 4733, 4734, 4735, 4736, 4737, 4738, 4739, 4740, 4741, 4742, 4743, 4744, 4745, 4746, 4747, 4748, 4749, 4750, 4751, 4752, 4753, 4754, 4755, 4756]
    representative:
      id: 4634
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.247370850736614, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0009374988317696, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.766082899996658, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8947235096843499, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.646211241521979, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1475246967577506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.08112896427440047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7862493763193903, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7864735182217217, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.31305297679686767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6455077818751458, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.320335843029787, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.40903635494883994, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.030716412616966254, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9663256615636993, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3919804737216075, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9036091010239357, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6149887649141367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8535247644397037, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7461581753990056, enabled: true}
  - id: 50
    best_fitness: 10
    last_improved: 40
    created: 39
    members: [4757, 4758, 4759, 4760, 4761, 4762, 4763, 4764, 4765, 4766, 4767, 4768, 4769, 4770, 4771, 4772, 4773, 4774, 4775]
    representative:
      id: 4655
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.708715650338298, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5375679071681667, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.157178578309523, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.48275225864642746, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.935537534777231, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.8053027178744459, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2886830666627609, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.17274961375128406, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15858056149302105, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.655119277227385, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7101477879071162, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6248761032623671, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.23880574554423944, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.039123424823654, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.109778374420711, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6020752406522158, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.885937927556674, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.731476341517284, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3431536082745215, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.04756475655277381, enabled: true}
  - id: 57
    best_fitness: 5.996579084997267
    last_improved: 45
    created: 43
    members: [4784, 4793, 4794]
    representative:
      id: 4624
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
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7733148906064937, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.25753442544205485, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.854966487622169, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.14618059510045572, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2679368969781661, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5102509527075407, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9669619295601193, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2356135952294845, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.020326725716653893, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3400160156356822, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.577565893173704, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -5.456973525173747, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.270065312459704, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8669583115067814, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2966454843309352, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.019628691144828764, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.11010359053568591, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
  - id: 64
    best_fitness: 0.026179489398593353
    last_improved: 46
    created: 46
    members: [4777, 4778, 4781, 4782, 4783, 4785, 4786, 4787, 4789, 4790, 4791, 4792, 4795, 4797, 4799]
    representative:
      id: 4687
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.42794972541174847, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4438644574604567, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4537487495678407, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09176657905055674, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4677700046104665, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.537122531626651, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6795255279807701, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2476639496707529, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.889151460283049, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.2747461501944923, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5129915673406158, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3702433584373321, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9548162357004695, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.061427241180280645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.021514304183794, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8410606931588164, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7731915030324967, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.48829691094512356, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5627149059692276, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1548623785889438, enabled: true}
  - id: 65
    best_fitness: 0
    last_improved: 47
    created: 47
    members: [4705, 4716, 4725, 4730, 4788]
    representative:
      id: 4705
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.172879315947093, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3068135955721554, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0019083297731730675, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4142253582719553, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.42866701366492627, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7778481790845847, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3546866734870275, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5023368906907617, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1971563437804629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19282286258310405, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.31060749973345236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.44694487009864914, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6321373751968582, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.055317953505557, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.016232015249634246, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2135630900590024, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7462003551800889, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06248632977262808, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.837107367302412, enabled: true}
champion:
  fitness: 10
  generation: 14
  genome:
    id: 1402
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
history:
  - [0, 0.45869920280576154, 0.009383464711233127, 0.06244287513273736, 0, 59, 4, 6, 20, 0]
  - [1, 0.45869920280576154, 0.021122829871986926, 0.07896290656228154, 0, 100, 4, 6, 20, 0]
  - [2, 2.1277797139073544, 0.03655761309860703, 0.21969575545669634, 0, 260, 3, 6, 20, 0]
  - [3, 2.1277797139073544, 0.03483054710483645, 0.21924834904932078, 0, 380, 3, 6, 20, 0]
  - [4, 2.1277797139073544, 0.05833539174705912, 0.28090662329956056, 0, 414, 2, 6, 20, 0]
  - [5, 3.0415918442928525, 0.12176468129462979, 0.45853455210470834, 0, 594, 3, 6, 20, 0]
  - [6, 6.158299082339453, 0.23713591201781933, 0.7971651417351949, 0, 650, 4, 6, 20, 0]
  - [7, 9.567466121405506, 0.5279750653577736, 1.7732640390940235, 0, 786, 8, 6, 20, 0]
  - [8, 9.567466121405506, 0.910399448306149, 2.006847009057025, 0, 871, 7, 6, 20, 0]
  - [9, 9.567466121405506, 1.2240125999308322, 2.3283390118169227, 0, 955, 5, 6, 20, 0]
  - [10, 9.567466121405506, 1.0950022351991118, 2.364799976074792, 0, 1033, 7, 6, 20, 0]
  - [11, 9.567466121405506, 1.4025897962530207, 2.415035595207062, 0, 1140, 7, 6, 20, 0]
  - [12, 9.567466121405506, 0.720790196146899, 1.7705882450559955, 0, 1222, 9, 6, 20, 0]
  - [13, 9.567466121405506, 1.1016613880836623, 2.206942024146706, 0, 1318, 10, 6, 20.01, 0.01]
  - [14, 10, 1.120669710260084, 2.2558618604569207, 0, 1402, 8, 6, 20, 0]
  - [15, 10, 0.8706647020926981, 2.076076890494995, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 0.9733368791029523, 2.1082932235415672, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.5390264588975504, 2.817644481867893, 0, 1700, 6, 6, 20.01, 0.01]
  - [18, 10, 1.3977379763914042, 2.6188762461473676, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.6505575009913596, 2.9269178706537695, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.4045911935829252, 2.6731405961428716, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.610359693231768, 2.8396635931638445, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.7819581990358941, 3.0931446310361115, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.521081034848588, 2.6045855736025643, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 1.7858204684551537, 2.9539395226421896, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.6481810979224105, 3.016094595007515, 0, 2500, 5, 6, 20.01, 0.01]
  - [26, 10, 1.7926874059073725, 3.064357151510409, 0, 2600, 4, 6, 20, 0]
  - [27, 10, 1.501623579316368, 2.809189170174951, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.8492052469899978, 2.912302977914191, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.3979657044864187, 2.4943719075947857, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.8693911781130086, 2.8290716101692355, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.4692504940137336, 2.740443310521674, 0, 3100, 8, 6, 20, 0]
  - [32, 10, 1.3330780511815146, 2.4824402132296512, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.1989799292520524, 2.53082819968536, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 1.9386417652244419, 3.116647293476168, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.2633512072312618, 2.6524982142512257, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.638291955902137, 2.870110479917248, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6665272090479575, 2.872366362733718, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.6187912387267727, 2.639329993274897, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 1.0927481184154457, 2.1501246508103145, 0, 3900, 5, 6, 20, 0]
  - [40, 10, 1.169952370597039, 2.3353931585614225, 0, 4000, 4, 6, 20, 0]
  - [41, 10, 1.3225023481663818, 2.4264581290792204, 0, 4149, 5, 6, 20, 0]
  - [42, 10, 1.4427396529562944, 2.562290502983367, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 1.0607954530322379, 2.230735198684272, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 0.9147058821276032, 1.8949992759616872, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.3218853900656813, 2.2513841591913883, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.3161896929648282, 2.2804622160413706, 0, 4600, 5, 6, 20, 0]
# checksum fnv1a64 1d032b3f82216253
