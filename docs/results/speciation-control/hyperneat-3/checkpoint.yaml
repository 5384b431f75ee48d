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

rng: 3809044484511367996 13866785292861966019 1443271288372564237 9356842649238758242 10995208255501970252 9816650891857137492 7483930363676262968 17280483830014205917 12703476143319246526 3684659461737828940 7769326616469397406 7959916731071098584 4435863034430781172 17036115400383626732 749037425836045290 8502073302808823111 13521999426007058147 1760549371392664085 16329873510538892036 9294003552774900767 3196034837314800455 11349871965600227766 1202096288450255925 6288942746973287980 6127068817893877776 3781153730159818243 15920044357875220644 4517557823273205393 8224172888790126287 8581561897892580665 16579479141387075786 12736162506082343250 10711816328601589111 15737092295753048123 10599001341329263121 12020152140677843381 5740796663857065001 15084992973456219877 4448765727274187773 8871371748466045007 12707609848722195875 7708627291090045812 13384963173555828852 10919383280053671004 13838194465632980280 1149390035148497807 1267209150174115057 14187548123157085113 12264418561456840995 13898342361834509067 7394560568900688602 6534660597028975140 2105877192022990957 13821415197621659625 5438799231902390028 5295178161167751058 3221005176698017738 2830429150329810271 11690916085562713705 12206870564169820711 18026885345474851401 673479966649059463 17684791030884698400 11366114815399586951 1373186803225905111 2149650907874347312 4477158957617631250 10043463066295571215 11411621495277960639 4092130343225203309 10210531901606741684 16853513424377548472 883869183150744419 9547213930792445303 17726271107347674374 10599513350301940437 14533332283264698058 5303754741281085675 6059903732644101131 7531231280093320381 17237760446408022402 6742041689855758400 2549965771545153127 12966196191192854875 10073302575070050952 13383740103323624801 7360492824331842714 8200992276524383471 17579943459990643184 11622951156848396507 16428108190968872699 4057421890994391392 15881759218141522472 7079471150128619780 14611793689936113320 4040582807932301387 10813304189715345414 1762490186885412689 15556099411757861758 16608248994010043374 6786284082326340605 11222515942958661188 11086817243354521760 11960664655601393035 1406406564867858317 8069718704454579361 16815405635666256085 1122467763291500236 8100429100048545738 4536889455831268031 7680994940183198914 16516779800235877979 1367173448884355288 11650330299145972415 3257543780199346072 12709819038988252519 14902193674160659945 6363103700650489085 2345963105064359674 6555886831537004567 15144973032775078971 11276099879051831164 17795628054456441950 4606975106933936349 2638581180074399105 1189821480155902069 9704055904142441311 9715885932306905936 5024197741141174095 890911427700862322 10639824345201282448 227001758147858610 3880746981241355562 10895229065777194632 16290714868701156301 5109229459620734792 16119516101630900665 7152146525533985354 17636350070996313220 13730191065456231496 4318719708541643974 1642200972711098281 9259392749267204537 9599137443190569760 182955962554191172 16446690385030594092 12698211142918280940 3457994093037323455 5014232985826096378 13391011038438420821 4667020328819878083 4962033175228145995 5921744505670124290 4995893205124046584 12448574645365439744 2114654765715776522 11103214443011055520 13846071721054348543 829169018829132992 8012824678168076660 7531906798194620711 970400232470903653 12736664465902471393 2204919859584338022 12445452727519876203 16423242219249999603 16932759128193914111 4270082799169058464 7704262100688260558 10378899844512323818 6733013785336825561 2565896920954888356 3337430478087084871 12230201933694810785 9243732686273209941 16421748659619263883 13366119951989783724 17789939844798825448 15834367136179922514 4638223133249081749 10501456526861425767 14570650592138967215 5451247357535224568 10666017145935796572 9206312990723619807 17600732829724970982 12890471151960181044 11906010397014028733 17434024516565692858 6107365269736306734 1334628344533770270 12632294385650094152 10511340212158224508 8516473371158031626 12593392051119426573 2246727270782656292 16183646342562870495 6619374047439399111 13618639222781193200 4351606738635041456 5622048766626161061 10071029453559582274 16135127338241442950 1893835325421702574 464371287016418777 6348061161831234598 3076360860433722618 18167217580258280433 7428042757130151900 10587217418160066439 12789641432824079433 17583755229225497267 3554283678924132957 10811616059447700580 10695837830067506909 3313712569378104962 7830767023815308437 15505919479991850778 11226494680243070930 12640392428982319904 8019584360655022472 10394284757304664520 8470588486301842893 8273855920997680017 8084095537327060224 9472353608904403793 1832079197043068318 14836143094939117348 10425830701841121053 7576413620260513492 4539111924252029834 9760273974139817329 9864541564226968865 8928761346527026095 1715324208579742968 18594037560181714 2056290947474395787 13325207267845275598 11059347561781857521 16981969821566715610 7914637320559342635 2758969910283621500 7643248541362096434 15036024250408689163 11871262701112616682 7874632691890132293 855390539856746756 11268197598226114687 8123587211151982274 4827976339464920385 7793896586672830861 12930850815580467189 9137952186427032358 3760361236302870863 1449722628720767001 15780966545669855084 390376528272448745 4950521606945604881 18249551650566236146 10053953221393112283 17096132657803590471 698205974270165760 5903742897419733327 5089462545722735978 17109545536373225949 13840402047472257412 7984106255574817166 2530021764305832743 5832717060941555023 9703256590783364777 6532593855957711569 646243133041071541 7017070912764344887 16993476291957700981 17061748438863719407 2353696680548180937 4778600359057362151 16237540874891181643 4884649555891268178 10706578238511910919 4135076799908997092 13780668142325425849 7017128358471016212 16120350857444929947 17635837351424685637 15672387777610928351 4022382244632360005 6279072805471890012 14211567014876266797 4878456038086148006 4683909072885967977 18387324698440193023 5107157544142818140 16223264631298017364 17977480496608159608 16706150893971974766 10274831741664233237 7230408050117001796 5349196264525620180 3823951837078882606 18353324395274460936 1029105591758202511 5115260159068019267 17642340031536973879 992246188793875662 8066382538224933887 1202067623164059196 12856933004996363311 4957403347075080079 11586806609395662996 12982625625472163980 1077982906391487892 41
next_genome_id: 10100
next_species_id: 101
threshold: 4.800000000000001
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 9, 14], [4, 5, 4], [4, 6, 9], [4, 8, 12], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 5, 7], [1, 5, 11], [2, 6, 10], [3, 5, 9], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1722350298542907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7125910809444895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.958203803169726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931573416514852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5669875023227818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5857471857478411, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3683960037109233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.796006296446113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4913529618668999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931573416514852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5669875023227818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5857471857478411, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7277466508153903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656201910727315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2101971749144456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.974614162506606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1638837964753392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656201910727315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01817831129839287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8008712828651894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5945803204180284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3167998671600983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.168738071330159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9369918728115034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5531735182963285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03903544371434431, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07543892154127291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9369918728115034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7277466508153903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656201910727315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5609479133887723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5929568869754918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.974614162506606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0366773751041753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1722350298542907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7125910809444895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43402111178969327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.739978289435582, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1347466127479853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2055931016412456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5609479133887723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.974614162506606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2834947409030107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37876258942330193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43402111178969327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5669875023227818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5116009288207852, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.742016584487526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4496062919996504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.230902119666387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8047409544400528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9071825007959677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6281782860916684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3964807055044242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7792323301237778, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.251307555013781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5106547644189416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.958203803169726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07519255382093534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931573416514852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6275907232918546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5857471857478411, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8285901726470586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9045225747269909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0439907813774566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13195726338682806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43402111178969327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.484268634364022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0891973606112586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4472329592332942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01817831129839287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43402111178969327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.739978289435582, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7277466508153903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656201910727315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2123327316458035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1923432666362066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1351572615879009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7125910809444895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8063568133977684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5206259761680763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931573416514852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5669875023227818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5857471857478411, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.94686531982487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0779500877119323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09466544760504408, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8047409544400528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.786975474822269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9369918728115034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5531735182963285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9628191077553687, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0891973606112586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.958203803169726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01817831129839287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8680664624847801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5857471857478411, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6789413229651013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6250305830658603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0366773751041753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9586695328457989, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.649744157610857, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.024807258698804624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4996879452089589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45985285595628644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.168738071330159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9369918728115034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.739978289435582, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10744443932228293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7869518898647603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5465716632604191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2580147559887204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43402111178969327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5669875023227818, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4244255300521651, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5006215695388578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8008712828651894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3214574035824467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4851704053180534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8047409544400528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45619574781834993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5450892221983024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17797879528212796, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.4827797062070873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7125910809444895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18700688373738572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6284088602448623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7706086841694286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.739978289435582, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6155160943562628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5609479133887723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.168738071330159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17797879528212796, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.184391590912246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3882189241541045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.230902119666387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8047409544400528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48161154665042427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.486635022217891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9628191077553687, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.230902119666387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3667181041866558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6435338957345537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4996879452089589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.168738071330159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.201163958292307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5531735182963285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17797879528212796, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.7204593524793466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7444766906091755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5673648818454077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22136109705111318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0366773751041753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8369856090251924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.184391590912246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4496062919996504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.230902119666387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8047409544400528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45619574781834993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4457751904165449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9628191077553687, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.184391590912246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0891973606112586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0065059598840773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.024807258698804624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9686108201503072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.604068501600044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22550333563394603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.739978289435582, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6402869308312329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5093436918699266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038334792447768884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0366773751041753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.516483838020512, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9515395257717871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37881980229556184, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9515395257717871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37881980229556184, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1947011205516772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.019935245741818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4544376957177743, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.3087810719058565, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.264095340275236, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4593513237537867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7245906323573814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13627635516948208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9632865447357075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6793000449194202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8381971158447862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.3640938789373342, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.4826603610227557, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06669745411397049, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.7147846527677548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5114889993049057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9632865447357075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0820807941920763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2976642393737614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6907656262070963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.619544104168495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.338433227184439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5095287442563696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.2839573805654525, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5227393647449978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5502387472163766, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7524704503908992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5611823311448352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4327651080931416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2531952277592038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.355256260490933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9913633188967235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37881980229556184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9507836276736303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.127340588830778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5454372853110696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003686267405050847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4701473599900154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1.0986318824130517, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9005810778774672, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4365674766682401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44547909608756375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26642767852905724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1173638100335896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2514578909961074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.259670228500047, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 2.0707746841994514, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.23490817079445644, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0579381426900998, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4365674766682401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12174663371675531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26642767852905724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.844084802398295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.133958984168266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1.6192229433206569, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.23490817079445644, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3594098785731865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5282468281119235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8060602226413947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.051691847938296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43297618384458464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1688667386597666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0820807941920763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.950734082328466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3810384057712575, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: -0.024325861775821966, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9515395257717871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19958461100182734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7868217872410275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.926084994143434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003686267405050847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.6401021639220985, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0579381426900998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4593513237537867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12174663371675531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7184535860209054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7361978600678796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0820807941920763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7104447660667877, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: -0.024325861775821966, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.377082744599996, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.264095340275236, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.8898189742785544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7245906323573814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.169975147421495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7132425894830483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0065999502270033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2018904993393813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: -0.024325861775821966, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8133313671120384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.264095340275236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8383238397867168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7245906323573814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2074246177973571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.169975147421495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8207068725947153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0065999502270033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5638550576961239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.7775116425053081, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9804410446699645, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.2418000254764236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.169975147421495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0065999502270033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.3365760414985555, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0579381426900998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12174663371675531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26642767852905724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3986468614795675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2596860504593557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1165033945588854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3594098785731865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.264095340275236, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4593513237537867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.276077025065754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7184535860209054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9632865447357075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0820807941920763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6944669667724332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: -0.024325861775821966, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.8453817604071874, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9515395257717871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3986468614795675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4464897059421262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4840313427895485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37881980229556184, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003686267405050847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6682531099116564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3112807583667236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4899524644965981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2192867808504175, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.4826603610227557, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6907656262070963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4479096656651634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9150910454253058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40613015749036585, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0437642836510346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003686267405050847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4174336478881386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.6813973900310919, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.2656722278571186, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6907656262070963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3870764527857182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7184535860209054, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3986468614795675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9632865447357075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.262730828354103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.950734082328466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2017615768346417, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.7423946985006091, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9661906453026656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.06880389565428555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8784601679213568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3986468614795675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9150910454253058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.51858308579843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.4977823018192196, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9399717146063296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8843121666527385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5144001917509969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09661120412995583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.835286164051992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.225828530578911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04713660687973148, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.9117968631760593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120137851814715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0575928734357618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0847099062744698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8701045383544697, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.9921180204701439, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6907656262070963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08184075529427204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9150910454253058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4840313427895485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6038225358954962, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9618780099793194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2272420587224311, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5854537634970254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003686267405050847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4840313427895485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 0.000848735059169381, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.41442464782702726, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37881980229556184, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4445797637028006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12174663371675531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26642767852905724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13713079658717187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0498742944643227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.766795179364839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 2.0707746841994514, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 1.4838611003729238, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10762824934815551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.573189323137419, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 0.3069231853476648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5339769760423044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4490628895738635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34414943269463283, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 2.0707746841994514, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.23490817079445644, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36478809007870994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0653976968654175, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: 1.4365674766682401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8311075496663021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31049407366366566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4014377824616728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.133958984168266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39939252287934496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2880446371786138, enabled: true}
      - {innovation: 18, source: 1, target: 11, weight: 1.7808121014623215, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.23490817079445644, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8597683537033394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5336906760269893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5202105473193468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3366045047115764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5953860874982024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.044907497246363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6868229980036702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8537327182642832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20246567337352173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35973401862196797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.016568715600922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2090173841770437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.737161777043746, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1633892407554112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7687752885872157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8688189352619573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11090264899327545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.421489441649041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.534791813476073, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.434323628812788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0338826541593387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3292636655935286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2206536939079817, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.84208217761375, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7803927386818247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8411874516512987, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5555586381953348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414926551492534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2663341621579767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3703792177214726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49912466981247344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.49082980426351, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3936393087846437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.341964126488999, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3881119637759065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0964815169266432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08305367695181598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2200377726865916, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0671310682927455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7147760682860766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4625405030598144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7567666631908576, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.827929587315588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7166288994882903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7882430007063272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7408231170343215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.075405734414537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.444324659326567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8740670261260695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8141612782976504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3312735538507834, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4896419118586262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7734621452160765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43722265207103894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7439578220528164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5854449050632646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1144634041414268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0520332484229598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0471446872767105, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.601962909581492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3036455122339756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3563893398549274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8258819796188808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3542164060273516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9066256048377541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2124134574775434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9587012203589529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.5078621983755784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9054772513542317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7348715299668875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5641594300193926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6724955151687391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.802071977190311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12712933315389852, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8412216993526282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8319383404088838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6516141973177857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5419477130469192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269559684976759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1797302937990706, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7579611217504127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4822277569946465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5334200942891365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6576929573211467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7198681538771139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5298546951684739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9632333543591238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.043182169023072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019861569252066946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6356062332462569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460397955641746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8100185121347236, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.998827344097574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3960799034037024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6316723206561761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11919661379047097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8734009838496265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.077339795256525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9745973683638907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6967059297887626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1599420700835887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13547562926481405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1211315063073393, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0034357085443915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2468995046787859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.693287736289249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.766446438925764, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7962795998141626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.418659391985311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536732017351201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9624630575538797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5649764464255995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.159438828399682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0966626080385304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.465605172235215, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.760075353025788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7460884351634529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8007651987376808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.361551817319686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0555371573191477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0930652498805495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508768326782076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2447390171639978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9067919857771125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7503792865455623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.432883800714362, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10015, 10021]
    representative:
      id: 9974
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1628804811055446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.756219675336594, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8484766599305145, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7208297320436197, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6775320009196535, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.994650827895178, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.10736398175985883, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9362118523195015, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.490440481803605, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9834068882629485, enabled: true}
  - id: 82
    best_fitness: 10
    last_improved: 87
    created: 83
    members: [10000, 10001, 10004, 10011, 10016, 10022, 10038, 10039, 10042, 10046, 10058, 10059, 10060]
    representative:
      id: 9969
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.09326016861307895, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6611362672843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8771931360101123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11478508232753445, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.11545232935092598, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5181652993774328, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.017554344548228684, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4364200835129846, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2429503746192188, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1970041596895438, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [10005, 10009, 10012, 10027, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10040, 10041, 10043, 10044, 10045, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10077]
    representative:
      id: 9949
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2160593876925128, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.264095340275236, enabled: false}
        - {innovation: 2, source: 2, target: 5, weight: 0.9405558652628586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7245906323573814, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9360957693276137, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12760559169366437, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1614514458308176, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9995807305554285, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8514624366687248, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.236290881227995, enabled: true}
        - {innovation: 18, source: 1, target: 11, weight: 0.39245012947336294, enabled: true}
        - {innovation: 19, source: 11, target: 5, weight: 1.1242125042544964, enabled: true}
  - id: 97
    best_fitness: 8.435455385975697
    last_improved: 99
    created: 98
    members: [10010, 10013, 10017, 10018, 10024, 10025, 10028, 10029, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9993
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.6572140969064035, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7432206936535122, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5115384021000162, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9135192156862532, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.00011813408425, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4789263807679532, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.0395886898053712, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.492593754569415, enabled: true}
  - id: 98
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10003, 10006, 10007, 10008, 10014, 10019, 10020, 10023]
    representative:
      id: 10002
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7277466508153903, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.656201910727315, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.2101971749144456, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21027193125566954, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6323633203077943, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05265789882490868, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.974614162506606, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6273472377744682, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5370305876728363, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07483398024749399, enabled: true}
  - id: 99
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10026]
    representative:
      id: 10026
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.1364822565470534, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8573319348287087, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3667181041866558, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6435338957345537, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4996879452089589, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37354503976715075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.168738071330159, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.201163958292307, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5531735182963285, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.17797879528212796, enabled: true}
  - id: 100
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10087]
    representative:
      id: 10087
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.5078621983755784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9054772513542317, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7348715299668875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6346898066273494, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.5641594300193926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6724955151687391, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.36390117598929284, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5942444382128017, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.802071977190311, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.12712933315389852, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012733719003959088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9845843233768712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25623033879308516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9796790112817584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0018534937985994586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2297542403673815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5024890321045488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28210304133884884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.254389008491833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8390840413227317, enabled: true}
history:
  - [0, 6.410129324869725, 0.08141143774990807, 0.6489504552284557, 0, 92, 1, 5.7, 10, 0]
  - [1, 9.77340400350031, 0.19390136808889935, 1.1647712542086468, 0, 125, 1, 5.4, 10, 0]
  - [2, 10, 0.31722513988551926, 1.4371915169984448, 0, 295, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 0.6050142161829233, 1.564423007127469, 0, 300, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.2152276879900454, 2.335262672030727, 0, 400, 1, 4.500000000000001, 10, 0]
  - [5, 10, 1.0934824910265715, 2.2292895871945166, 0, 500, 2, 4.200000000000001, 10, 0]
  - [6, 10, 1.8280623837090388, 2.470262653832941, 0, 600, 2, 3.9000000000000012, 10, 0]
  - [7, 10, 1.739193817821461, 2.138079676379282, 0, 700, 5, 3.9000000000000012, 10, 0]
  - [8, 10, 1.9249987540855218, 2.5056969914636653, 0, 817, 7, 4.200000000000001, 10, 0]
  - [9, 10, 2.250252912806594, 2.5285594785497953, 0, 918, 4, 3.9000000000000012, 10, 0]
  - [10, 10, 2.0791927647468564, 2.471368776661568, 0, 1000, 5, 3.9000000000000012, 10, 0]
  - [11, 10, 2.5437764400133234, 2.9781327348520685, 0, 1100, 5, 3.9000000000000012, 10, 0]
  - [12, 10, 2.5254959955732086, 3.1118310037719197, 0, 1200, 6, 4.200000000000001, 10, 0]
  - [13, 10, 2.2850796535621645, 2.720488083363902, 0, 1300, 4, 3.9000000000000012, 10, 0]
  - [14, 10, 3.052578512831767, 3.178623707734964, 0, 1400, 4, 3.6000000000000014, 10, 0]
  - [15, 10, 2.6926329515723895, 2.9642616839792346, 0, 1500, 4, 3.3000000000000016, 10, 0]
  - [16, 10, 2.3668976552620964, 2.8100685002574046, 0, 1600, 6, 3.6000000000000014, 10, 0]
  - [17, 10, 2.834007575756065, 3.1739827570474, 0, 1700, 6, 3.9000000000000012, 10, 0]
  - [18, 10, 2.266028711097056, 3.0247055805658296, 0, 1800, 6, 4.200000000000001, 10, 0]
  - [19, 10, 2.509622207697482, 2.6778475402866175, 0, 1900, 5, 4.200000000000001, 10, 0]
  - [20, 10, 1.7884791711490453, 2.492508424322116, 0, 2000, 4, 3.9000000000000012, 10.01, 0.01]
  - [21, 10, 2.5078098518992284, 2.697933645898436, 0, 2100, 6, 4.200000000000001, 10, 0]
  - [22, 10, 2.485336260318966, 3.0166720467025097, 0, 2200, 6, 4.500000000000001, 10, 0]
  - [23, 10, 2.428490020534413, 2.7746142179478683, 0, 2300, 7, 4.800000000000001, 10, 0]
  - [24, 10, 2.7489677190514374, 2.9199783489796403, 0, 2400, 5, 4.800000000000001, 10, 0]
  - [25, 10, 2.1385648610653263, 2.534526792702464, 0, 2500, 5, 4.800000000000001, 10, 0]
  - [26, 10, 2.1453668532993264, 2.6750081182384506, 0, 2600, 5, 4.800000000000001, 10, 0]
  - [27, 10, 2.06211250571241, 2.7182496787027275, 0, 2700, 5, 4.800000000000001, 10, 0]
  - [28, 10, 2.3886177786365264, 2.754790024808638, 0, 2800, 6, 5.1000000000000005, 10, 0]
  - [29, 10, 1.9082213322548554, 2.542810191896694, 0, 2900, 4, 4.800000000000001, 10.01, 0.01]
  - [30, 10, 2.2298562065672067, 2.5081702673333077, 0, 3000, 3, 4.500000000000001, 10.01, 0.01]
  - [31, 10, 2.310981869124071, 2.7657885991747646, 0, 3100, 5, 4.500000000000001, 10.19, 0.15]
  - [32, 10, 2.2357417865917415, 2.221502736021181, 0, 3200, 5, 4.500000000000001, 10.22, 0.17]
  - [33, 10, 2.335512553231743, 2.436604842688128, 0, 3300, 6, 4.800000000000001, 9.9, 0.01]
  - [34, 10, 2.1904669586209526, 2.3615550336955664, 0, 3400, 5, 4.800000000000001, 9.98, 0]
  - [35, 10, 2.8022337562846378, 2.6243008407525616, 0, 3500, 5, 4.800000000000001, 10, 0]
  - [36, 10, 2.470896299076273, 2.5585099191566476, 0, 3600, 5, 4.800000000000001, 10, 0]
  - [37, 10, 2.385603639770798, 2.4661521650936327, 0, 3700, 5, 4.800000000000001, 10, 0]
  - [38, 10, 2.310086560166432, 2.638451743656664, 0, 3800, 5, 4.800000000000001, 10, 0]
  - [39, 10, 2.6886612574900015, 3.012340880668912, 0, 3900, 7, 5.1000000000000005, 10, 0]
  - [40, 10, 2.5542057675296963, 3.0548242551420284, 0, 4000, 7, 5.4, 10, 0]
  - [41, 10, 2.992028056578023, 3.218697281936446, 0, 4100, 6, 5.7, 10, 0]
  - [42, 10, 2.257229463070577, 2.7757916072650146, 0, 4200, 3, 5.4, 10, 0]
  - [43, 10, 2.4186554985980537, 3.1394390314915612, 0, 4300, 3, 5.1000000000000005, 10, 0]
  - [44, 10, 2.351402866936963, 2.859535483872316, 0, 4400, 4, 4.800000000000001, 10, 0]
  - [45, 10, 2.4669856449482017, 2.801775869871658, 0, 4500, 5, 4.800000000000001, 10, 0]
  - [46, 10, 2.508414554154933, 3.0998868794087113, 0, 4600, 4, 4.500000000000001, 10, 0]
  - [47, 10, 3.357496722285242, 3.4832841593774604, 0, 4700, 6, 4.800000000000001, 10, 0]
  - [48, 10, 2.533104743310495, 2.8059621583145473, 0, 4800, 4, 4.500000000000001, 10, 0]
  - [49, 10, 2.9211747757758313, 3.113482863750081, 0, 4900, 5, 4.500000000000001, 10, 0]
  - [50, 10, 2.7865158225391577, 3.236065024420034, 0, 5000, 4, 4.200000000000001, 10, 0]
  - [51, 10, 2.9402069216065767, 3.166799585968264, 0, 5100, 5, 4.200000000000001, 10, 0]
  - [52, 10, 2.6697430396189503, 3.1663787272707613, 0, 5200, 4, 3.9000000000000012, 10, 0]
  - [53, 10, 3.1662702771816917, 3.3595326072858316, 0, 5300, 10, 4.200000000000001, 10, 0]
  - [54, 10, 2.2344099498476613, 2.7983378659425577, 0, 5400, 10, 4.500000000000001, 10, 0]
  - [55, 10, 2.9155350268860953, 2.9971592010741563, 0, 5500, 6, 4.800000000000001, 10, 0]
  - [56, 10, 2.853037034115958, 3.038001098246229, 0, 5600, 4, 4.500000000000001, 10, 0]
  - [57, 10, 2.2860379249395906, 2.7471627958634044, 0, 5700, 4, 4.200000000000001, 10, 0]
  - [58, 10, 2.887880239295065, 3.12482828565709, 0, 5800, 7, 4.500000000000001, 10, 0]
  - [59, 10, 3.2588843797755875, 3.3099563089762403, 0, 5900, 7, 4.800000000000001, 10, 0]
  - [60, 10, 2.5605090548745535, 2.969008223678926, 0, 6000, 7, 5.1000000000000005, 10, 0]
  - [61, 10, 2.579620865496798, 2.8022363615336694, 0, 6100, 6, 5.4, 10, 0]
  - [62, 10, 2.5438421670635205, 2.6045528240372073, 0, 6200, 5, 5.4, 10, 0]
  - [63, 10, 2.163562044938292, 2.7586701971096885, 0, 6300, 5, 5.4, 10, 0]
  - [64, 10, 2.978862179303594, 3.1996017134879944, 0, 6400, 5, 5.4, 10, 0]
  - [65, 10, 2.8419240712015283, 3.05873126974376, 0, 6500, 4, 5.1000000000000005, 10, 0]
  - [66, 10, 2.4694116563207618, 3.115455417465511, 0, 6600, 3, 4.800000000000001, 10, 0]
  - [67, 10, 1.7655624132122523, 2.6834302093142854, 0, 6700, 3, 4.500000000000001, 10, 0]
  - [68, 10, 2.607610854320216, 3.254429422601848, 0, 6800, 2, 4.200000000000001, 10, 0]
  - [69, 10, 1.9508461360987266, 2.6673984347120316, 0, 6900, 2, 3.9000000000000012, 10, 0]
  - [70, 10, 2.2073093794160634, 2.7146209996106294, 0, 7000, 3, 3.6000000000000014, 10, 0]
  - [71, 10, 1.8216771640228466, 2.1247814910598932, 0, 7100, 5, 3.6000000000000014, 10, 0]
  - [72, 10, 1.538385356678799, 2.239216882524765, 0, 7200, 7, 3.9000000000000012, 10, 0]
  - [73, 10, 2.4916577894447633, 3.174960393886014, 0, 7300, 3, 3.6000000000000014, 10, 0]
  - [74, 10, 2.5863257028356794, 3.6382334291328973, 0, 7400, 3, 3.3000000000000016, 10, 0]
  - [75, 10, 2.820287582958021, 3.831165996900091, 0, 7500, 1, 3.0000000000000018, 10, 0]
  - [76, 10, 3.2249867456495362, 3.8150729501839367, 0, 7600, 3, 2.700000000000002, 10.01, 0.01]
  - [77, 10, 2.1978943757188443, 3.360752352193513, 0, 7700, 6, 3.0000000000000018, 10, 0]
  - [78, 10, 2.1778994224631822, 2.620540792507418, 0, 7800, 4, 2.700000000000002, 10, 0]
  - [79, 10, 2.83335029613784, 3.2436425302341982, 0, 7900, 7, 3.0000000000000018, 10, 0]
  - [80, 10, 2.1166940524074302, 2.9078918461734506, 0, 8000, 8, 3.3000000000000016, 10, 0]
  - [81, 10, 2.1745711237264507, 2.868253607492398, 0, 8100, 4, 3.0000000000000018, 10, 0]
  - [82, 10, 1.5245015502882955, 2.4184242122072095, 0, 8200, 5, 3.0000000000000018, 10, 0]
  - [83, 10, 1.9682529056307196, 2.5791261900952223, 0, 8300, 8, 3.3000000000000016, 10, 0]
  - [84, 10, 2.2861612732868424, 2.7779272243366133, 0, 8400, 8, 3.6000000000000014, 10.01, 0.01]
  - [85, 10, 2.1346592174241126, 2.4521829238018173, 0, 8500, 6, 3.9000000000000012, 10.15, 0.15]
  - [86, 10, 2.7862435626018014, 3.049674680042515, 0, 8600, 5, 3.9000000000000012, 10.09, 0.09]
  - [87, 10, 2.6033672218468156, 2.9393511763226567, 0, 8700, 5, 3.9000000000000012, 10.11, 0.11]
  - [88, 10, 2.733935721535035, 3.187338476068508, 0, 8800, 8, 4.200000000000001, 10.18, 0.17]
  - [89, 10, 2.577179986196851, 2.813207114383744, 0, 8900, 9, 4.500000000000001, 10.29, 0.27]
  - [90, 10, 2.7242725225315474, 2.99886340203498, 0, 9000, 7, 4.800000000000001, 10.25, 0.2]
  - [91, 10, 2.898768045914106, 3.0121337382330533, 0, 9100, 6, 5.1000000000000005, 10.5, 0.32]
  - [92, 10, 2.7191293835250137, 3.2535089327369437, 0, 9200, 6, 5.4, 10.74, 0.48]
  - [93, 10, 2.641516046666086, 2.9850921765917238, 0, 9300, 4, 5.1000000000000005, 10.36, 0.28]
  - [94, 10, 2.546539108207082, 2.9827379770396907, 0, 9400, 5, 5.1000000000000005, 10.2, 0.16]
  - [95, 10, 2.402970984773001, 2.991561704993093, 0, 9500, 4, 4.800000000000001, 10.41, 0.28]
  - [96, 10, 3.130243197009851, 3.3035339326335422, 0, 9600, 4, 4.500000000000001, 10.68, 0.51]
  - [97, 10, 2.0769540033810854, 2.8485952337543963, 0, 9700, 5, 4.500000000000001, 10.63, 0.4]
  - [98, 10, 2.488145162725407, 2.7645954287563073, 0, 9800, 6, 4.800000000000001, 10.48, 0.32]
  - [99, 10, 2.161075469617141, 2.628131475500378, 0, 9900, 4, 4.500000000000001, 10.36, 0.3]
# checksum e68a9759de2db3ab
