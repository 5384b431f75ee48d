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

rng: 7615048981622912457 15318216069193357689 4194183531003916305 17829864561663025513 18316971301680076664 11601250028736017153 14091982867941961018 10647003265898618401 2727391770896845066 9579115820922233493 15668600443716612032 2484582479141900284 14592983847592565018 17936376651898779588 3649542883562534766 12631601432207001248 4413460327449977044 7673251241927429377 16877513761202073322 17723373345026266421 4511221184588105009 8918846681635728297 11145164471575407138 16819340456300132773 13755024944098265922 4352905852806016187 12596850088532189274 4177045606425020758 379709876286676028 5687421807516089359 15688026488113157401 7507655596418927804 18421114155394991380 15231352228972934257 1414724494719798809 17920142084530931696 15275653815332524018 1838498809552832080 9375563744502787806 5090678529469327639 11233278456914367906 9805536940318857781 18216200945423404333 13268941066642099963 14841764344866304078 13733928765315970815 18060048923529856185 1851327325549326186 6679427624460655642 12516281582295885829 1684317356908388230 2646252183508205257 4963781223979561886 11840949280539540436 14551634072000185603 1450473100563653827 11038339328044104907 3634911757646267367 11677740733921392610 4745384451890001252 4364339599095458891 12081419183196452736 964423525097600152 15952651316251183078 15398995668405361388 16340133996218271193 10404578821060812135 2458361650728275458 9684912941845632917 12260683801030322172 14325528061658941521 13478370105911899185 10020733752116332082 11951931198231670347 8938020424095831742 12962606705566427184 3478623285450812997 9372587361323346635 4429570256859778051 12318622148185910000 3517465593508197529 12796477474846959628 17954250330163540593 11709854699252130259 2521839212396072549 16347008461375549524 7227096703055673659 12465945931919870275 14515491455347265988 7602557146562346046 7375073307160929836 8156488882857429116 8804483739697240659 5224302857543146031 6354400318855317313 9376475465535615737 15331104253919064456 14946112281900121542 11898770666817973092 90295641528846933 15801802865191061225 17768277287708939027 14789075187771399056 5293981628569221125 17518948176151122399 6137771325628874132 1349640361164351366 16228249483392512039 16313942912068888353 13252403055716221006 17870217440079639956 11706080351876175908 17202471599563393444 18241832595524559004 17194083214970044750 12368958947730723180 30356001452162941 12462812667291682874 9298636740090938606 9359821994787178571 11227809000299292340 15669783892129579767 3550347282680755147 7757786736635881274 2168493951380946319 11609541650857845866 8548199856903550910 3630721454334192110 17437192668868702179 9742452270253890941 3756909679582558535 11225827856492789669 17650482636788038547 8479212087020216767 17296620898690744214 7115502219819712121 17483745421842606239 9342764684344882639 15508283459393068245 5774690718287576650 7669924110430624824 8213170261123663503 14490237898938883905 16584539244298009343 10195359312933191571 7249741358042561657 12092297541195413126 10908095590521181857 3604764161568284984 7196060648153675610 3605112244663256643 5345927533531803034 4838102619682637429 16745910462149629917 11777593136926978902 15911576400003845466 13596419447342315635 9146749955161040815 4588233825939648517 14260332907002471587 16052164385832168762 10140145816566604180 4048412394155222699 12351468716966579164 18416481002141539705 13020711591259105947 4850639981672309351 4018842035553308133 10466780502679282047 5888401546577324483 12511764515770867622 17732229895918662519 13562487159300441661 4398775885961012995 10970262293321407289 11042445983025802668 3566478679734290608 5543183602765563091 8865711230526289000 16923992589194523335 7526932363439019927 16237989783554961582 4697797346468127282 836838988243517306 10402121844121050552 5684443867388274609 10893145888876745339 9286831385938634723 9217365968123330715 12216551817110151979 14376233767625311373 17081959272141011063 18333008923486952570 12737134582756583991 88644045694680687 13164053922763373626 13369335509051850675 9690299834956641320 2551665035083222308 9450010665918234234 10661038538967121554 11755206345610658635 13347164907001493412 1636845585738774161 3883403804330152031 6449323890873681716 9655651940613893088 8886177776306903430 12293029609834217277 16533719463731365807 496652375933873661 3750058218717819359 17186946009434722637 1199304449384966002 7718635738919787322 6280902887188650928 5333614760726792095 3245420634820111046 13239254591255030699 16117476098883662396 11211783203760102682 4777345978000213302 6602161022905916185 8364568557695204090 8038665795253007286 7001920231073124260 1579060472368786187 10604236383736405899 17675236304503678353 17256143072357112928 9075913504610450307 5592392884285626567 10274140941299853485 1143461240539364168 10586005326168718531 16334170040446192950 13858898787023162661 788115431017972113 6303514727159634044 16692934052001372362 6196679246657600923 13808921498520306253 5323846426631719400 11193943748579203426 9704511318535320053 1907960982348589716 5433412181021666454 15459888583168890508 12140942719046610044 16562021314006236204 18166689862247761004 18246357049469454369 9381158182433643631 8009397579160477601 11151265006473705153 5514101029747981011 843672020574866179 14596541157512048432 1634324243081773853 13657284990402585591 6183672816355967830 18038194627021646860 17010999265436685939 3844135333871284326 4117580518069632751 440598526536679650 6412137033430521485 881877573356799251 11728430157875157152 12403836672554576109 5300354793150547329 7934003309128884027 4131081278860632020 2567353497857609148 13729762612964766123 12692010359461342657 4846955834178237197 16942961008040230265 5128479535582908050 11167506320611751570 17750492020255366652 15330534441838361273 8975198415765278894 15200942550469503602 10386410073489449142 15340116880513784573 14320449049963047933 13356091709608167063 15925348371502637513 7381267738718127269 17259525578027828353 16350780282794239322 360806828212805046 2849662090073433730 9629562526674805143 10813346593685875469 8389698834308693782 7252874698293430364 15446684247602515374 4582455675921923477 806444892068404070 18394568410459829840 12532225333892019734 14712687933829302066 15896757528645498046 3550813229307002082 9662651517648573168 5811839844142119433 10818116800031369086 9426262389554535683 17603269768029714205 1989548118583766615 248
next_genome_id: 10100
next_species_id: 19
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 13, 22], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 10, 16], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 12, 20], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 5, 8], [1, 5, 13], [2, 5, 9], [2, 6, 7], [3, 5, 10], [3, 6, 11], [4, 5, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4870868938808585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.740541496722428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.532034644428423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8727502052563852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3224750420047776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08100926492781435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5943207446355196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9841089190884302, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16301329625934868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.460145653706566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.317996345111414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.102713455651654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1170510691435525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2835144976638361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2327386010309404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7980781904779894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44129791347681246, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0139730293669635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949601789935256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0332613814805316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.788285817969316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.36960651450029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6777982756208292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.356221884411168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9546863185221612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28192608547578984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1638073918838081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27814419856427336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5752242638126496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3222036397622596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7141328943187558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7025324068970615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8480337992567704, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8236993522401863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.921804142704931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4437789404516392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3039089653000024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18991283060070718, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.717985981019766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949601789935256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0332613814805316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.788285817969316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2470182365979937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.93105156048559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7407377109182048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2327386010309404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.600152323956251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2197859684411626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4854376957605064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.202229357843845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.194646897366007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012829804900705566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.274452645882268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.717985981019766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4854376957605064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.788285817969316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.760075353025788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.948862077297874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2704651331859753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4788323828409192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.600152323956251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5148108818024226, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.971576763086746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3689662688446318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3127232620698503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9767149611153081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0850744419848942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.466740108161916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.09546032168726, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8176781850544086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2000907302069832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9150853706321773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6777982756208292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17431510193467695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27275413300920553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949601789935256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1222497425462411, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.788285817969316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3366199430079219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7627907244583572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.600152323956251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2179085720151264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6468968714727188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.433998421016339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7522344223565887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24659828686964264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2725616463587537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.600152323956251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.421535730223849, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.118548838845193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9571556213869932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6777982756208292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14742680463825808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5199494330990512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4521194793278487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5014540053963257, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28192608547578984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7713111618981239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.264584169743781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5250551263997911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10287260376384803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3081397782807138, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.717985981019766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.823236166515438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.14619281074145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0056818459828853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31499322330126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012861641691435638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9554889601578545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.084366414214252, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8236993522401863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19072343114483525, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.49007017107610834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6466983472748968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28164292606343827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.23930956336977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7867220688310979, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.184015624562261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5578338690653244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.118548838845193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9089255872367381, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5272949463398555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.012861641691435638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4521194793278487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0539313655450475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7109645950336089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27814419856427336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9767149611153081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1479927730196646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.09546032168726, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.913616021762279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5435921151460603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.317996345111414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.639102473976638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0180806668952192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.056374905184984836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27609542368224277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4587537268147206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44129791347681246, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.971576763086746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4045697950968947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6079145893540145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26127255492064905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7639398614108226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.08142562734469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8236993522401863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0223565746087437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17914528863807277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4437789404516392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.23930956336977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2647319427730134, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2179085720151264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45308816386053485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.310682899923203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.36960651450029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7021064431897882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17431510193467695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15466160465163592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.837345324983558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4801323918974654, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28192608547578984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8342055804832227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27814419856427336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5752242638126496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3366199430079219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.770332946380615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.63900071576242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8480337992567704, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9937260426030807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2051401044140406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.760075353025788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40353808085286047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02621784050606127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7732105261403932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7396217924790875, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8181382284756147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.118548838845193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.626807136266819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24659828686964264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3391900387430194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4950244001899417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5994934032325996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8910607027329929, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.249594322438224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1947626822028858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.14619281074145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5393504105794047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7473134960755569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31499322330126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15466160465163592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.837345324983558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2921736328919917, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.971576763086746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3689662688446318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9507748731921455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2687525814162287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4045697950968947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6079145893540145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26127255492064905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.466740108161916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.09546032168726, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.206198871068934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8708136628432106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4854376957605064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7890736897663251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06523766927661301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24128900310213114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6762399394776999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7396217924790875, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.050153370138387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9554704767970892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4854376957605064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4333484303239028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0464804131760617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6038121757225343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.023715255044807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3078073318986504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1871813411646044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3396667913899964, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5438428147592056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7684875668384323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3224750420047776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07563968224540041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15466160465163592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.837345324983558, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.864028451688955, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108541449074885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1564626455199441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0658942894422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.11073954231467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.966310393618819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7413194201279159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7368827123333965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2629388568714655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2659302999318665, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.466807624853055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.112580397710096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6383675204283206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.277023406418316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7732097387676421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.650433212949316, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.255158549110694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8142190833589577, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6549568550778075, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6219911795026196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5154926228197656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0011249861167792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474456426924154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5344848536436275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108541449074885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0382357225689913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.689551164792449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15292393996325782, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.133302345773358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3829587136269752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7067392863779565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1554762720889897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108541449074885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.636911510123854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1850162303940324, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.213239083001123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4620374199328403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5971710212179767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.057804384805972, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108541449074885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6787559865823554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0632712666718818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.580941073086465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02391856405954812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6742663890977392, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.855391160660142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1254736826638436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2509484622622265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.046088336659472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7110518576876123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28699931778722954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5762786919458174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5092732020274227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05579389345419594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8796199465988723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29930975188065956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2120091716813945, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2030837088649159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6289274230558299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.290224919205908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2078969288575787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2628097047886522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4108541449074885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.121783923068503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23473416693188792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6870517675433869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6185749453225986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9192602746737155, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40385655570399437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.0997431747117625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.06043821659674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9534220750178299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18616880991041945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2661131959786083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9862040561639538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3772391500654573, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8425912674307936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.320323982698024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.735934815709431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8746017994439332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.106915908804399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4424977408660304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2521100691300906, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8535968506691362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5858520161826709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9280100242024283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.560145525457068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945524183253097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7916207264838133, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4586733544685224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2485555133626711, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.967562852715615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0686262424296546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5143121461443894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.356767546164119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.9561901701877313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4835835719934083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.769814906790408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.946040229460255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3156835306283972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9714796501949114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.561040887253819, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.660378831796101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2323541860646174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.319432623187992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7182998236325093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7561238170945974, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.504374285539945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2667126972973921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5599024431113415, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.748738374898994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3333088720024383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46775846885366773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9601163822050696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9106542859482163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1577106557697203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45653481022795994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0854067243972987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0715514489618085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17945821094815764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5231258569629498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.503904268097182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.385179370488686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1487318716375614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7816468186442442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8263001785487076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.234779349137125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2995287273844975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.076955973929925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.4514451171682525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7564534385042947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.963372549090374, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4029297169086585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.680381246761266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3988743142523443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17029616338244374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4155809899475913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0788602713380797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9239169041734736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.015283106567454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5713030763409883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.785347271661275, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0491965998851507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3182926822473442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2517305535978573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.020581034448964752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22320155409315134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28992019886248754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5187669586856667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19421160392671602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2159617723753686, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.952454952256764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17842289106291687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7163285185480293, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.244188232008766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.127951979130995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.51410813639526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35743280479152584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8262307991704967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4782333167944945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4450759738479653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3621299434451747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16556447345781988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7293501733056474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6147946027719081, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4502765281468033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.32107761302574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.539854997969684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7194401621373567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.056493618935648096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.773104404384731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0031879089400377314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1339281342728695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.92812571933037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.224429993195539, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0504122854454756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31527366030840764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0395384238052052, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6775313170092274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9565609423513689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7226097553036228, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.332568682796477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9653233018528338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7005318657527635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09543588150597251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6715493621545834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.213849311850094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31610168879742784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2638044671154034, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26596546373873636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9046768994563084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9443617069449124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9905749190510842, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5008704616149872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.036197175526758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3581752109565473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1063992445430824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7817873949642398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0881074380685423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5332329473812512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6756769395029408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1837897422096213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5474251927768642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2820000400524885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0637661706283608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3630913142525003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.141562939914749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.321526544136754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4903816362822926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26685419765643725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.062147819362021184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.334185128978995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0946416475387823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9663557810778628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2560058408715378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.265667269330464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16007011970511997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1279233757655416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08277984229661042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7367564326049478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.279051094148006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8830603228317897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5686512120792238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.678959184201396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.024320371566935894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.376000346314534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4149924459865786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9828342009883997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27750376293822315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.715411383693726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2117863927916366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4545369474126753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.829879762377101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.26727614701026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24668788258597407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5645773415433496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5424003536768196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2836890022772458, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3197037160562302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.309355466697055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7492477904700365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.530309391872422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6525106017498189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7996529407947923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4830989634086882, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.000302763995306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5124713546417325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16202453842983622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.864328354359264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2954372791599111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.168870330281227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.228169718193492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1069139263409125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.629485333315789, enabled: true}
species:
  - id: 0
    best_fitness: 4.261606666129219
    last_improved: 66
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10033, 10034, 10035, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10053, 10054, 10055, 10056, 10057, 10058, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9931
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.708528777909954, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7349545889767464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2101888348392826, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.118548838845193, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.505022035747589, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.35114548824522024, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.766224411050713, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.984445182383616, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6854991873816731, enabled: true}
  - id: 17
    best_fitness: 0.6929044063105292
    last_improved: 99
    created: 97
    members: [10032, 10036, 10052, 10059]
    representative:
      id: 9999
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6563693626284917, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7732107461831088, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2085167246105407, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9414023645744545, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2287826662528645, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8851539843251117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.390247414312681, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.55007674423792, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.26659547517545, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.7701250734190817, enabled: true}
champion:
  fitness: 4.261606666129219
  generation: 66
  genome:
    id: 6652
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4870868938808585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
history:
  - [0, 0.5297227999420285, 0.018902763271577142, 0.09391625956224992, 0, 8, 1, 6, 10, 0]
  - [1, 1.6898265817498626, 0.09950331197122755, 0.25838144154149584, 0, 110, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.18500347608091175, 0.3460205683173896, 0, 200, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.2532379495660056, 0.4018537451214046, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.24975714998343992, 0.3595612888385192, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.3197561952311624, 0.37123852981759514, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.3063936585007683, 0.4059656211863463, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.3289716143220593, 0.47564549888184565, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.4253736755049913, 0.4837753893407545, 0, 800, 1, 6, 10, 0]
  - [9, 1.6898265817498626, 0.5049614798622616, 0.575890547101783, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.4199524765258883, 0.5809048025499653, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 1.6898265817498626, 0.48511780151593653, 0.6189291350587888, 0, 1100, 1, 6, 10, 0]
  - [12, 1.6898265817498626, 0.5844900415315093, 0.6949993579627096, 0, 1200, 1, 6, 10, 0]
  - [13, 1.6898265817498626, 0.5580787372844607, 0.6742817461886642, 0, 1300, 1, 6, 10, 0]
  - [14, 1.6898265817498626, 0.6038791955334318, 0.6894814333858891, 0, 1400, 1, 6, 10, 0]
  - [15, 1.6898265817498626, 0.8197137264706416, 0.7752364050662045, 0, 1500, 1, 6, 10, 0]
  - [16, 1.6898265817498626, 0.6410167824101769, 0.729348819704519, 0, 1600, 1, 6, 10, 0]
  - [17, 1.6898265817498626, 0.6550303471758984, 0.708382237970337, 0, 1700, 1, 6, 10, 0]
  - [18, 1.6898265817498626, 0.7532208603973299, 0.7807157742799333, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.8545655847702248, 0.7785226480997183, 0, 1900, 1, 6, 10, 0]
  - [20, 1.6898265817498626, 0.9299161577932143, 0.7522202437925669, 0, 2000, 1, 6, 10, 0]
  - [21, 1.6898265817498626, 0.6803994183049511, 0.753389112645279, 0, 2100, 1, 6, 10, 0]
  - [22, 1.6898265817498626, 0.8297094671360111, 0.7743249411787871, 0, 2200, 1, 6, 10, 0]
  - [23, 1.6898265817498626, 0.8165317867314679, 0.7448376544045212, 0, 2300, 1, 6, 10, 0]
  - [24, 1.6898265817498626, 0.8491577032410098, 0.7625771916998598, 0, 2400, 1, 6, 10, 0]
  - [25, 1.6898265817498626, 0.8130807287650977, 0.7731972767725437, 0, 2500, 1, 6, 10, 0]
  - [26, 1.6898265817498626, 0.8028052372142234, 0.7183588488945035, 0, 2600, 1, 6, 10, 0]
  - [27, 1.6898265817498626, 0.8076299655589523, 0.7846994456495593, 0, 2700, 1, 6, 10, 0]
  - [28, 1.6898265817498626, 0.7026248218219544, 0.7603397417853052, 0, 2800, 1, 6, 10, 0]
  - [29, 1.6898265817498626, 0.7173812168831474, 0.7083597753344334, 0, 2900, 1, 6, 10.02, 0.02]
  - [30, 1.6898265817498626, 0.6846601220116091, 0.7451527123933027, 0, 3000, 1, 6, 10.01, 0.01]
  - [31, 1.6898265817498626, 0.7795309516360112, 0.7756393785913762, 0, 3100, 2, 6, 10.05, 0.06]
  - [32, 1.6898265817498626, 0.5124766738848247, 0.6203548757902629, 0, 3200, 1, 6, 10.03, 0.04]
  - [33, 1.6898265817498626, 0.48797359686012987, 0.6456520407257287, 0, 3300, 1, 6, 10.16, 0.18]
  - [34, 1.6898265817498626, 0.6219978553141522, 0.6702206875096931, 0, 3400, 1, 6, 10.07, 0.18]
  - [35, 1.6898265817498626, 0.7226823858829658, 0.7256935188772908, 0, 3500, 1, 6, 10.49, 0.38]
  - [36, 1.6898265817498626, 0.8603829152204608, 0.7388781423574625, 0, 3600, 1, 6, 10.79, 0.42]
  - [37, 1.6898265817498626, 1.0193067426909663, 0.7386292349260295, 0, 3700, 1, 6, 10.62, 0.31]
  - [38, 1.6898265817498626, 0.8905608837897756, 0.7610492229895208, 0, 3800, 1, 6, 10.42, 0.21]
  - [39, 1.6898265817498626, 0.8022122035403899, 0.723541038783795, 0, 3900, 1, 6, 10.34, 0.17]
  - [40, 1.6898265817498626, 0.8511333247743719, 0.801218046470729, 0, 4000, 1, 6, 10.18, 0.09]
  - [41, 1.6898265817498626, 0.8630379950285806, 0.7482897947329121, 0, 4100, 1, 6, 10.08, 0.04]
  - [42, 1.6898265817498626, 0.877828475724694, 0.7559077799050522, 0, 4200, 1, 6, 10.06, 0.03]
  - [43, 1.6898265817498626, 0.6874316662306978, 0.773361936305291, 0, 4300, 1, 6, 10, 0]
  - [44, 1.6898265817498626, 1.07920619920077, 0.7471105731944493, 0, 4400, 1, 6, 10, 0]
  - [45, 1.6898265817498626, 0.9263893157439128, 0.7523986246797909, 0, 4500, 2, 6, 10, 0]
  - [46, 1.6898265817498626, 0.8381657660191945, 0.7670536186921139, 0, 4600, 1, 6, 10, 0]
  - [47, 1.6898265817498626, 0.8608853842287587, 0.7719568910123926, 0, 4700, 1, 6, 10, 0]
  - [48, 1.6898265817498626, 0.8958212376810067, 0.7713897475933298, 0, 4800, 1, 6, 10, 0]
  - [49, 2.3589107282834876, 0.7928739333039241, 0.7577999281912078, 0, 4951, 1, 6, 10, 0]
  - [50, 2.3589107282834876, 0.783634084883092, 0.784298402831876, 0, 5000, 1, 6, 10, 0]
  - [51, 2.3589107282834876, 0.768333664831131, 0.7718396961510884, 0, 5100, 1, 6, 10, 0]
  - [52, 2.3589107282834876, 0.8235245409955629, 0.7721443929982865, 0, 5200, 1, 6, 10, 0]
  - [53, 2.3589107282834876, 0.7854895191491715, 0.7826081746785882, 0, 5300, 1, 6, 10, 0]
  - [54, 2.3589107282834876, 0.901165767014609, 0.8254223416610559, 0, 5400, 1, 6, 10.01, 0.01]
  - [55, 2.3589107282834876, 0.9868455452439477, 0.749462117359951, 0, 5500, 1, 6, 10, 0]
  - [56, 2.3589107282834876, 1.001693066165367, 0.7543023108771123, 0, 5600, 1, 6, 10, 0]
  - [57, 2.3589107282834876, 0.715959909436448, 0.7615845864308016, 0, 5700, 2, 6, 10, 0]
  - [58, 2.3589107282834876, 0.7277962731368749, 0.7357435907262586, 0, 5800, 1, 6, 10, 0]
  - [59, 2.3589107282834876, 0.8588811264978449, 0.7765334369183952, 0, 5900, 1, 6, 10, 0]
  - [60, 2.3589107282834876, 0.7986001972477067, 0.7669200552465633, 0, 6000, 1, 6, 10, 0]
  - [61, 2.3589107282834876, 0.8346782201149003, 0.7676580083449549, 0, 6100, 2, 6, 10, 0]
  - [62, 2.3589107282834876, 0.8604937657461613, 0.7735996954743224, 0, 6200, 1, 6, 10, 0]
  - [63, 2.3589107282834876, 1.0122529601462886, 0.7540512024530511, 0, 6300, 1, 6, 10, 0]
  - [64, 2.3589107282834876, 0.7364995114051893, 0.7728693428684735, 0, 6400, 1, 6, 10, 0]
  - [65, 2.3589107282834876, 0.7937123200994963, 0.7754068869487202, 0, 6500, 1, 6, 10, 0]
  - [66, 4.261606666129219, 0.9984781073044365, 0.8415741590269195, 0, 6652, 1, 6, 10, 0]
  - [67, 4.261606666129219, 0.9555663159853526, 0.8401509712819988, 0, 6700, 1, 6, 10, 0]
  - [68, 4.261606666129219, 0.7964606219735074, 0.8436903800288048, 0, 6800, 1, 6, 10, 0]
  - [69, 4.261606666129219, 0.8256976491654919, 0.8496728639960783, 0, 6900, 2, 6, 10, 0]
  - [70, 4.261606666129219, 0.958449995881129, 0.8306051855310288, 0, 7000, 1, 6, 10, 0]
  - [71, 4.261606666129219, 1.0958540263846643, 0.8704692313986481, 0, 7100, 1, 6, 10, 0]
  - [72, 4.261606666129219, 1.0668470760497295, 0.8110864429339547, 0, 7200, 2, 6, 10.01, 0.01]
  - [73, 4.261606666129219, 0.7778916595854218, 0.7567211868957833, 0, 7300, 2, 6, 10, 0]
  - [74, 4.261606666129219, 0.91467612637182, 0.824271264584359, 0, 7400, 2, 6, 10, 0]
  - [75, 4.261606666129219, 0.9602559754264385, 0.8435309798808793, 0, 7500, 1, 6, 10, 0]
  - [76, 4.261606666129219, 0.9914300129061988, 0.8260635903628655, 0, 7600, 2, 6, 10, 0]
  - [77, 4.261606666129219, 1.0082966165844345, 0.8489499616440046, 0, 7700, 2, 6, 10, 0]
  - [78, 4.261606666129219, 0.8928944566765576, 0.8432595182662691, 0, 7800, 2, 6, 10, 0]
  - [79, 4.261606666129219, 0.64385964641583, 0.8022518006073814, 0, 7900, 3, 6, 10.01, 0.01]
  - [80, 4.261606666129219, 1.021350461823794, 0.8287766608873103, 0, 8000, 3, 6, 10, 0]
  - [81, 4.261606666129219, 1.0086054422998059, 0.8293905740831518, 0, 8100, 1, 6, 10, 0]
  - [82, 4.261606666129219, 1.064190096892698, 0.820077985947947, 0, 8200, 2, 6, 10, 0]
  - [83, 4.261606666129219, 0.862923358259717, 0.8172819304333362, 0, 8300, 2, 6, 10, 0]
  - [84, 4.261606666129219, 1.0190762224764252, 0.8295368500623661, 0, 8400, 1, 6, 10, 0]
  - [85, 4.261606666129219, 0.7489464827436939, 0.8231986898905272, 0, 8500, 2, 6, 10, 0]
  - [86, 4.261606666129219, 0.86717681819893, 0.8211045271732806, 0, 8600, 1, 6, 10.01, 0.01]
  - [87, 4.261606666129219, 0.899268471556764, 0.8407520592618828, 0, 8700, 2, 6, 10, 0]
  - [88, 4.261606666129219, 0.9590905802073553, 0.8369872571485821, 0, 8800, 2, 6, 10, 0]
  - [89, 4.261606666129219, 1.1080829298424317, 0.7802816081876243, 0, 8900, 1, 6, 10, 0]
  - [90, 4.261606666129219, 0.8738961017644366, 0.8302017594682957, 0, 9000, 1, 6, 10.01, 0.01]
  - [91, 4.261606666129219, 1.0107206743394506, 0.7808848116943697, 0, 9100, 1, 6, 10, 0]
  - [92, 4.261606666129219, 0.8514705614406768, 0.7754783231082101, 0, 9200, 2, 6, 10, 0]
  - [93, 4.261606666129219, 0.8939428377080696, 0.7966535812512355, 0, 9300, 3, 6, 10, 0]
  - [94, 4.261606666129219, 0.885281605174639, 0.7834376831859713, 0, 9400, 4, 6, 10, 0]
  - [95, 4.261606666129219, 0.9648200299461426, 0.7891069432011821, 0, 9500, 1, 6, 10, 0]
  - [96, 4.261606666129219, 0.9650489272878789, 0.7954151725517565, 0, 9600, 1, 6, 10, 0]
  - [97, 4.261606666129219, 0.991868485222858, 0.8399966758070024, 0, 9700, 2, 6, 10, 0]
  - [98, 4.261606666129219, 0.9003360235678187, 0.8191104189191132, 0, 9800, 2, 6, 10, 0]
  - [99, 4.261606666129219, 0.7002455170876903, 0.7510282077015855, 0, 9900, 3, 6, 10, 0]
# checksum 84a4c8e087f16585
