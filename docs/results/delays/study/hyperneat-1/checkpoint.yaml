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

rng: 12187134620784332767 842571052318208132 1192909869708109140 8920486515542025996 3909937336218963614 2962543401290234468 1601647205353860757 8088628171366280270 821719999433921477 6272117857471133197 10478052488439522217 17844679241643270041 3686614365455324798 15247565475744526278 12466788135680220279 4836745683791639587 1352898175341900266 10971929098607939450 7878204819495953356 10515471994184382826 14201944229755906395 401179535028402112 6980554693352850087 6956037219563363996 12801716255695580635 14962866214182856464 5058680406068333003 17978995923606759497 4757436670394750437 783583709570368796 6714699932018998191 4614189408933967381 16883025417409196044 16845374660350062821 7776812263937076472 6669630247831543505 17168927598563726356 2038815821034779247 17020451056719520177 10443267716708463232 12681010334433312567 3715032075104719571 2939376350351743729 6147158109627509062 7343806415195511936 16201519260122688173 6096474664726747880 13533672550494906594 1511882546874675590 5931508997871251304 7752490209235878431 2471101510503654132 17231106138425702996 12326935697733876431 16582674505933241676 2057926763175606345 889819330099817755 13678273025689423241 17614725091006484507 17145829407434137714 4417859449621928134 17959898196925183684 18085322868446513602 3552346085360971094 1073778766278842828 6700467926532268954 1287639272594761410 11618637828509774231 3797473538930617986 1909459262842223335 3020519728949021444 9898911744391230895 8834157725777685681 9649007848765462701 8837444088417539024 10266129825773328338 8187604594985038518 568469858714550505 2736572194001516778 10496745008069793077 15396702095080373131 6225215701971226909 12421708362824864630 11191216603010033691 8815309561602182665 7755608922193287920 10840033609381422842 1623595984164644944 13961995207129975952 11856714436696041981 3922402354915870896 7402239509443577445 2392777440964821044 18435805200125125174 5510117751625533595 15043068943058244831 12947746197024839868 17738812778931191471 3665868822181416565 604914053401586882 145197479061495658 14983938566089740392 6209942946945194822 5567169166696154824 15841708080164723546 15925707981183919039 3357393664146978784 9503292874138442547 920147600923436043 5583001813753849581 12951222578973340682 17645477539270383226 6098553997302419132 9760941410617723415 3935638034567692419 1090041170894737455 15006064605524585180 6272755807424162719 7385006281491161273 14126521152840802149 1413557093351998698 4018094222963777094 5051881272519974302 13793632525346859486 1394923569955169058 9992244998599016569 16325509027218926654 2505074928877054933 18398087678293879621 6957804681055593216 13490040033081480654 12985571531392193248 4879776807039975253 15669821290789769136 8018670559747624218 1788791086791701354 5164404268845231964 13683705188798939364 16078151767633546536 3597641637404411762 4717999854682313692 4593944493967136821 6796867232667498005 4815919170900170517 16722734747637949602 12514247862976789500 11181405075714624897 4692090021536439984 17898051968566176925 6024896010549593177 4914713992244782159 7423607776292218177 16790418557418739466 13452832014377029884 3230000308057130185 7715171782228984038 823024597698913611 17906222458490576132 2581517445788153608 9917535836458711247 13062809259191247374 15313607095420672582 3436661850306920741 12951537290378639915 5220528584730285447 4678541417291224368 3161907242834578477 7442515012598718157 16344102029403421587 3077358098958697545 10479616749796929661 2906703232534673472 3101103044117849335 2135554128796484355 9177935428529767340 4063451214203055273 6694994835349704840 13571261104212595393 106757728766806258 14646165827587066449 10943534944678620496 7000630056626290711 13087823094305927066 14718354208931586906 18306244792221063199 10989355804442070493 3541619804295032548 8978700003342361845 12407457108432194644 10993763136980471144 12335141239538454706 929561803556392099 17326913823077212558 2078693549181849786 4555047569783281457 14198642448062897855 2854147481654982079 13778877438177711406 7242463534541258320 10410823890168885307 1072147558325282570 17886157183034437391 11220265068844302016 6682127704036803365 12819801809745989586 5574909361015529451 1564094340238561542 14860593760783850478 16203710998529148351 11467576490451524702 18428352349824824733 6039103744578380834 2554684835381410006 11305081299492633186 7332273618640597542 17539769541917560069 15420928502001739573 12968634119692031447 8290375157000576732 17553545773025360114 17023831491394347271 4933237671006873718 17464941514065885235 4753590329993235543 15800488565083191250 4521269785608299717 2721810195063554041 9622864792578883568 4964312121258681243 10137349079389638970 10439648831771197609 16168903129690839664 9471867614717190825 6478646448936375994 153317633013118847 17989576865774037112 9656499867857898710 14655863517959959482 14764377751127255919 8700387340449066208 9512350469030675443 1772145782690378139 2430658195697134735 6101878476049355942 18393962313341434521 9922268409517190761 4096472887747215601 6441995191190937286 65126459315627406 4709998481188337841 8663538983751122454 13266900695653706974 13248885672037426010 2759631647308873766 7981553257129875476 6675173084076711412 14729458233222286460 1232360064967385105 2443372509494685739 6021689463380213686 13897676939771896877 14164485760316776168 10541603344046499479 4698782734500515089 17380877624643566922 13816786775900983233 14520797382457798639 5573843905213577160 4415406988970148513 2137669197124430606 579016113531814269 14736882360853598772 1762800245639948954 11313971494779946925 3943248576155794202 3757992386878840432 9834617913035191338 5086578041253645058 17796846721824592467 10273688834406521414 17499084981369671379 12236497736210117327 14974589963311478610 14637506119830814854 7649698248087222323 11264326389953444335 2275766717226966569 13645436433416434770 11814602254651431752 3193524804431908378 5284367624561083195 13311521067956763593 1441003954493159987 7115484856429383980 7010402134528381430 18409727564560354132 15644034432163382635 11224850397917713645 5197844070419999766 6701075677297455618 13745696799458088441 12024562249661499582 3970185864373594396 9983736261878284220 15376487828842579625 12304521586509786531 5111320046632875913 3428172401455796159 11353364425223288406 13891879671449656703 13682479242393955373 15567061323960147680 78
next_genome_id: 10100
next_species_id: 34
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[0, 6, 8], [1, 5, 9], [2, 6, 10], [3, 6, 11], [4, 6, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4916773034454973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012407395867997717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2583564915733959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6162662763652905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.101787209368885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5894932750622637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1982517948207605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8382883347358783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9135742114936788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8400758419452924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25756159182884664, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6976030017402568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36268776599063673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1786386460459388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.628618254599395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321844839669449, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39484939555633025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.988635713002094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48280684669538215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0007962057035789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8447118987396964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24463442007141156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44239653960474046, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5751775080492951, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2511687541578653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3105242698128838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3041159944540692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6882678249160123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.004217832786342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06089031134759609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40888559285686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34224406617628583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6166201678004789, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.545401266545868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3825068962991538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5769416792290178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7125594433999796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7337305933564247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4953301036961487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4796748069479393, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6463317173611536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.568071044358754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6340966696681183, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5802318461124986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9221347875113106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.331105991058736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6226539034890927, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1861099861657212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4327208765793191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5829889512281361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25756159182884664, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28520033770366937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1402480016920347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.639371284132788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8964093209065189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5592377702480437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4179579895687837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34272823006347986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945838686862414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1871461957711433, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.389798424183071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9106963411414414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31737080711864335, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3986177890903069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5478487579060558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8366511839333883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25756159182884664, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104727085746762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4737684595621507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6654278445507584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8730711228782346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4040107919922307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.378830055622053, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.060076260118985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.782024807360368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4563661576771735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13693096780094483, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.793437983539125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7611315871212656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8140583055436121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2014324631115705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.500577288183229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7608116644944807, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724232678977528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.314438969921407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6805319938744679, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005874521580508163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3781943296826945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7571763231691153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18544228364132778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10923762608878243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8919235690136375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.22139680629322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.61811197521102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1196114772260277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5537585464869934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3269413783119703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8560982959708885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6373367022186619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.946012716169766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5152127422627674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2666001117220196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3524892743826197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1348836606931977, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41908642378680727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0051881189639174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0872899874300497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.151316465551709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3781943296826945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2666001117220196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7135384426374977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628436752077815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769489590999679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02824013407141643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.394047962380263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5919433073284046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3410068429063093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2430481795138542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.757445050008889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12928595847169738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6226539034890927, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.128735898411891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.82395779425299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3821512931655553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3269643694642443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9924006164478497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8974769338422348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8078020627055288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.504410480920306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9341331739316958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.311241382629807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1912761765355893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44239653960474046, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2836541693679791, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.561469069036403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287721282600464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6527379721760549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3120436571815546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27578468928369226, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.128735898411891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0957290675752744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1060233588309796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9924006164478497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.284521122576853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43758809074073185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5361809701016875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3521489865555492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5618900413113788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8680460035491833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3500277905546172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12550163698685424, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48280684669538215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8069165943825158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8086153366674119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8426033346601591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44239653960474046, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.597677243878549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.007868150462581047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9330003049765054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0609991540850394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18396255701941366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0544884102710443, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769489590999679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5894141896036659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.642294597225677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07407788126865626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5693118896596074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.214610644439741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2909745707526205, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287721282600464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010130503020602089, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.77212413657023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2793420024073709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7924042968546259, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9148615089552204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2825685987457346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20623588637649093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5493229769931139, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8147081497782668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7153708556776505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39577254293717057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16605010554345384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0308369893125846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.477462656041153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.288478633582156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2434886917324401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3026813623043334, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.539488969143521, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02824013407141643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.394047962380263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8366511839333883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25756159182884664, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476094332241386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6491211631138237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03152933932709284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7662368470508825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476094332241386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5552639047560206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321844839669449, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3879032697686524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9095901669001755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0301961629220906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1139423288065715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43275251508535706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19024361175486232, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3105242698128838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1785779947379278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.680203899202763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.288478633582156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04175819388381849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0908332035158897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6620606249298737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13693096780094483, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5054779162099345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7643712955621125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3781943296826945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9642839220621813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2014324631115705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7900129923426826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628436752077815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5977402440925681, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03705863166187185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863779746558217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4179943416438126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07540433811281931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2889620671911897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7900129923426826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628436752077815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0834218888687652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06862758193616397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8069165943825158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8086153366674119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22991560751668214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.024408468998705, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7281052777177708, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3591786581176442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6086637521297005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8849379144055389, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.678384110565345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2520801365786052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852296167854246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39577254293717057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.786420863599565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4808509324399703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8373033392090333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6770306368064809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24854074710088658, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3154230640326734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6286849587016017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9000818113021857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7093626143058134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.167018745923179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8439608837804515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7777879529625346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.786420863599565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4324076038747187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4785037421519746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6448765098090019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39577254293717057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.786420863599565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8069165943825158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.025183220121966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8086153366674119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11922125282798979, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3781943296826945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.917243481078742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852296167854246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11157978341565405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7900129923426826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628436752077815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3105242698128838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35414275937835615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9000818113021857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7571763231691153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852296167854246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769489590999679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683929606087177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02824013407141643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.016526926179452117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.394047962380263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2038113532808226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9526944801360173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39591719936122827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.384989838903932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02879632223266293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6432930075268137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03152933932709284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3120436571815546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23451211673965397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25216958422449265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.656120166895745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6924285714045372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5913081383362595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9376496375063834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4156610409556331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.5091807643427946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2384628065683363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30836410646478135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4953301036961487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6226539034890927, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9875805179659631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0787514828313471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104727085746762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6692880228701941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.768245732380662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5019717708509233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13605953331954468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104727085746762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7553189332018371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1544578640750347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2798134973744446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07461009474063313, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9087658265839986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.009509596824169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06461994593778103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2014324631115705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476094332241386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38988109845627034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321844839669449, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3105242698128838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7957537612271386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6877139716827386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7571763231691153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852296167854246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5420297312995355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13693096780094483, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04382564355402163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983172375475725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14475461249541724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02824013407141643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524000912645013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5381193555039611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.394047962380263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.359503861979905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36268776599063673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3373359451088542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.284521122576853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5997188854711846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06563552610854076, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0159762278259556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12337414010276768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09914822888801228, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2767863404756602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9000818113021857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5928097305029643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6226539034890927, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8069165943825158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.958589560829191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44239653960474046, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476094332241386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.023577545510190978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44885492097873864, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36268776599063673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.288478633582156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.040274881674046664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7030429473847937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13693096780094483, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1824707608131166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44226739150351424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2666001117220196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2484611364585554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17243346657303116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287721282600464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9647147861072343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7337305933564247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.130630493426478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5769416792290178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25974913277309797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4953301036961487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5815220801079063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3504560699405173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489809876688558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5637679744042696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3873029790901963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.149071814936244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5033040118282001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.624649827439844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8086153366674119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287721282600464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3120436571815546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18062711646648555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27578468928369226, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4672848652078126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.217075619394562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9279778172970503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3120436571815546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6701149002556407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14267029899562478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0765914166241055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4520488150040307, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25710727777288434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9770231273718437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7027647292881103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.375154822765296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4555810333956021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5804778981719284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26007669661976823, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.027696443475059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10176427881321815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0037420138216699705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39577254293717057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8430971443515745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36268776599063673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.862273652160871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6981027171487912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2687931244118222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.726318315473875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104727085746762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5819498512058898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4348438400387975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4234866529140136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24392337004456666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
species:
  - id: 0
    best_fitness: 0.0005071590542554117
    last_improved: 73
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9957
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.19366871604447766, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6842909937971667, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17045623281945088, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.03152933932709284, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.10403629086133065, enabled: true}
champion:
  fitness: 0.0005071590542554117
  generation: 73
  genome:
    id: 7374
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
history:
  - [0, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357826e-119, 0, 2, 1, 6, 10, 0]
  - [1, 2.5918060468148113e-11, 3.3241697537686047e-13, 2.6726979137287943e-12, 0, 113, 1, 6, 10, 0]
  - [2, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 200, 1, 6, 10, 0]
  - [3, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 300, 1, 6, 10, 0]
  - [4, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 400, 2, 6, 10, 0]
  - [5, 2.5918060468148113e-11, 2.8427060250978665e-13, 2.5883584774827733e-12, 0, 500, 1, 6, 10, 0]
  - [6, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 600, 2, 6, 10, 0]
  - [7, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 700, 1, 6, 10, 0]
  - [8, 2.5918060468148113e-11, 5.183612093629623e-13, 3.628528465540744e-12, 0, 800, 2, 6, 10, 0]
  - [9, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 900, 2, 6, 10, 0]
  - [10, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1000, 1, 6, 10, 0]
  - [11, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1100, 1, 6, 10, 0]
  - [12, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1200, 2, 6, 10, 0]
  - [13, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1300, 1, 6, 10, 0]
  - [14, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1400, 2, 6, 10, 0]
  - [15, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1500, 2, 6, 10, 0]
  - [16, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1600, 2, 6, 10, 0]
  - [17, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1700, 2, 6, 10, 0]
  - [18, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1800, 2, 6, 10, 0]
  - [19, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1900, 3, 6, 10, 0]
  - [20, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2000, 2, 6, 10, 0]
  - [21, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2100, 2, 6, 10.01, 0.01]
  - [22, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2200, 3, 6, 10, 0]
  - [23, 1.569021861661488e-08, 1.5716136677083026e-10, 1.561133122006256e-09, 0, 2322, 1, 6, 10, 0]
  - [24, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2400, 2, 6, 10, 0]
  - [25, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2500, 1, 6, 10, 0]
  - [26, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2600, 1, 6, 10, 0]
  - [27, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2700, 1, 6, 10, 0]
  - [28, 1.569021861661488e-08, 1.5690218616623296e-10, 1.5611570408988207e-09, 0, 2800, 1, 6, 10, 0]
  - [29, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2900, 1, 6, 10, 0]
  - [30, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3000, 1, 6, 10, 0]
  - [31, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3100, 1, 6, 10, 0]
  - [32, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3200, 1, 6, 10, 0]
  - [33, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3300, 1, 6, 10, 0]
  - [34, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3400, 1, 6, 10, 0]
  - [35, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3500, 1, 6, 10, 0]
  - [36, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3600, 1, 6, 10, 0]
  - [37, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3700, 2, 6, 10, 0]
  - [38, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3800, 2, 6, 10, 0]
  - [39, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3900, 2, 6, 10, 0]
  - [40, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4000, 2, 6, 10, 0]
  - [41, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4100, 1, 6, 10, 0]
  - [42, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4200, 2, 6, 10, 0]
  - [43, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4300, 2, 6, 10, 0]
  - [44, 1.569021861661488e-08, 1.5690218616615262e-10, 1.5611570408988211e-09, 0, 4400, 1, 6, 10, 0]
  - [45, 1.569021861661488e-08, 1.5690218616615492e-10, 1.561157040898821e-09, 0, 4500, 1, 6, 10, 0]
  - [46, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4600, 1, 6, 10, 0]
  - [47, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4700, 1, 6, 10, 0]
  - [48, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4900, 2, 6, 10, 0]
  - [50, 9.762350144518563e-07, 9.919252330684712e-09, 9.713093378126634e-08, 0, 5024, 2, 6, 10, 0]
  - [51, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325985e-07, 0, 5100, 1, 6, 10, 0]
  - [52, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5200, 2, 6, 10, 0]
  - [53, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5300, 2, 6, 10, 0]
  - [54, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5400, 2, 6, 10, 0]
  - [55, 9.762350144518563e-07, 9.78201923254862e-09, 9.713237782250834e-08, 0, 5500, 1, 6, 10, 0]
  - [56, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5600, 2, 6, 10, 0]
  - [57, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5700, 2, 6, 10, 0]
  - [58, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5800, 2, 6, 10, 0]
  - [59, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5900, 1, 6, 10, 0]
  - [60, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6100, 1, 6, 10, 0]
  - [62, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6200, 3, 6, 10, 0]
  - [63, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6300, 1, 6, 10, 0]
  - [64, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6400, 1, 6, 10.01, 0.01]
  - [65, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6500, 1, 6, 10, 0]
  - [66, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6600, 1, 6, 10, 0]
  - [67, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6700, 1, 6, 10, 0]
  - [68, 9.762350144518563e-07, 1.9524700289037127e-08, 1.366729020232599e-07, 0, 6800, 1, 6, 10, 0]
  - [69, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325975e-07, 0, 6900, 1, 6, 10, 0]
  - [70, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 7000, 1, 6, 10, 0]
  - [71, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325972e-07, 0, 7100, 2, 6, 10, 0]
  - [72, 9.762350144518563e-07, 9.777148116731782e-09, 9.713278183558755e-08, 0, 7200, 2, 6, 10, 0]
  - [73, 0.0005071590542554117, 5.081367690670848e-06, 5.0460799596266546e-05, 0, 7374, 1, 6, 10, 0]
  - [74, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7400, 1, 6, 10, 0]
  - [75, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7500, 3, 6, 10.01, 0.01]
  - [76, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7600, 2, 6, 10, 0]
  - [77, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7700, 2, 6, 10, 0]
  - [78, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7800, 2, 6, 10, 0]
  - [79, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7900, 1, 6, 10, 0]
  - [80, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8000, 2, 6, 10, 0]
  - [81, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8100, 2, 6, 10, 0]
  - [82, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8200, 1, 6, 10, 0]
  - [83, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8300, 2, 6, 10.01, 0.01]
  - [84, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8400, 2, 6, 10, 0]
  - [85, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8500, 1, 6, 10.01, 0.01]
  - [86, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8600, 1, 6, 10, 0]
  - [87, 0.0005071590542554117, 5.092897807479908e-06, 5.045999261800261e-05, 0, 8700, 1, 6, 10.01, 0.01]
  - [88, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8800, 1, 6, 10, 0]
  - [89, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8900, 2, 6, 10, 0]
  - [90, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9000, 1, 6, 10, 0]
  - [91, 0.0005071590542554117, 5.071590542554207e-06, 5.0461688759900944e-05, 0, 9100, 2, 6, 10, 0]
  - [92, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9200, 2, 6, 10, 0]
  - [93, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9300, 2, 6, 10, 0]
  - [94, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9400, 3, 6, 10, 0]
  - [95, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9500, 4, 6, 10, 0]
  - [96, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9600, 2, 6, 10, 0]
  - [97, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9700, 3, 6, 10, 0]
  - [98, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9800, 4, 6, 10, 0]
  - [99, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9900, 3, 6, 10, 0]
# checksum fnv1a64 1764624b983bb567
