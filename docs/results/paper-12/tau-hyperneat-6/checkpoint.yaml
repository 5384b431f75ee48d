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

rng: 4254544549456139955 10625217018494699581 1046991113049209508 17454715631182162983 8699110748122689082 17941845241352929278 14347654090310090979 9901199104260973823 16876664164235518069 9791504108524665264 13877430667357967372 7618759308699074265 15590553055973343799 18291661163556227221 157790402324575248 7799117063757246533 16794035008575985298 1040985844110042690 6113950572757379829 2465478257011398117 14803250966473535415 17454394868363078217 13278444210410635333 5184367784455560584 6411978877861694367 14251554944127671159 1469021488773593273 10670900921097888616 8933989623610028428 8909734107868794305 17386574740229336076 8549518782895183018 14090034728216320752 6449887780875405933 17021886007730982697 1971254788649944054 18239259270509555827 13121428154843307203 3227989319674932950 593448015720339232 11639433784132886662 4965796323940358901 14277325927270422922 13173799485314870803 15336630317184311671 5658920613724799406 7156139370890546134 15656382230306347005 14338155910371647216 2303742420376215040 13157751236161398703 15853425708253998945 15564273549129127519 15901446011744962540 492221224949161073 6074345369868050561 15123365409238995185 7627011943183901256 1640226919792629934 2801926825731511485 6095772926948981502 16211616267761148286 14639272836103142347 8937545742656894883 9695840701919402002 1140692119193559793 1329278861764692220 6932484585810740011 7434265244650937258 18118734472448257602 9338678145957504216 15695030884318213877 1315807981233333474 13667614096133173708 7697149368581210333 3920766432275321691 13313451140732805013 11141770527532567473 5511807703263191679 16880121610799013979 6518206704802782226 16972709203322098235 10125834325305036089 7441618307969867284 12910680783941113261 3698496377874718825 18306231565155091899 12840419834228062676 15095040779163022203 17832229249194290319 13622102465164311006 15005459252655160042 5216799013212916813 11602128822931329580 11698738029572910255 14659420444937526621 15662372337856770132 5640775158976191268 17720640476272527072 2820942299239624525 16063797838900020984 14473782183471461838 15319558119337905903 15564387666954241717 12971352322553959640 9411631707503561228 8063878796228636854 4052332462874275379 1548622251069188988 13836213284850594607 3209484587191655288 11089931808312021031 15585562105875257776 1335728703355704463 8552410964269035158 6926410526535413622 12179134191627206551 2287532381570804603 6189214401772758594 6897036262129423349 6260859672274214284 15587774384883984836 1111984986880964146 4282259830786383823 14140116182449613116 896753695374413100 13586478373822120465 11882736596587308768 7081968830587939529 12790369671893788622 12469256353335343234 18421211290854569759 4447275013054542881 3499699984952403705 10633344213080150544 5749940264045087348 4652431738786031372 132454433098630736 10496022448037144796 6138387818607732007 12559520946053929010 12322262751075638361 9698635292521001708 11777962185628888415 16045159287102455809 7596087639633946079 1242139370465512001 6258258439400842003 1102352809726607231 608852460003054731 5585155283384078974 6193716112868474729 6997661922412875791 6265313714058470460 4690740467311309169 14015184491955149550 14290826083421654409 5453442301414752591 13881711307407996927 2080384830041424001 13643863646126100535 14943204221311527951 17788070040942689543 5918014406628891604 7044110203467999520 17338783790022472724 8983831812468906187 10198689659671383342 1331563581165573799 2582646959082095883 14971650912405878391 17019476773139970762 16326389801613993489 2064367877429091447 960906549147176187 16933122082977492641 3603788132577989450 17845487642891152595 10223726497360866016 10003720029850463677 6055920563059067091 4833073981499131139 12903573999604289380 13196695729840441208 17308417834955720194 17445164927198580452 11087955686534013030 16423644078700266440 17739745739419537577 10751499979299865089 16051024920574263042 17708910525870589624 2971157157427712073 687397561691787637 3663833582395517240 3085638809220929650 8441684121001911303 1025766191528410834 12880250815144980588 7170074927445567271 8940041440249879355 11595078636203461691 16532711007080395011 10995009297108058028 7258822439505680435 7610618711544703196 14557994013922105180 8364639899445554481 15785538763692553366 3973497577612974051 2793351051170695918 13652117080501742271 13745434284708132328 17079973436773234531 592295203695568185 15937164607515009135 14835544938642302264 7139965063633893335 9933891202542030315 10080560801333726976 18332782423079074956 4777521146140530115 4189022520463745227 18409389508123273378 15861423891547323741 3813876702727222132 7676189286531571459 10477403237129009685 6010580813130596646 13214406745364224146 12997092732971862145 6097016595059459312 13171112501117375199 1131386866877514290 17202713195391040135 6653472950871964351 11801128697340518234 12882316582285145117 10069833467189277031 14045195297815829885 5288567266642708293 9943390799485968185 10233067688140694988 11999616551845699694 14392509487005503817 12789552452096986649 3634030593265615506 14764873679144648951 3090661177922471927 17059243681332727943 3456943455639479424 5422033792312602284 11606316157935513136 6440657668823377401 482924717266165666 17983000990296314855 6163794443822034618 1928606654794928499 8155821153089851186 203793322919871963 13601608942222313880 9288618138027057021 6510873980617510556 16705233569823731343 14302425198963464226 18004254004479337713 4330166595755918138 4146773079225610344 17183468674259957351 12712951937389620307 14391484104962417225 18388759122004351530 10359050301992400558 3927223737500178422 8856396861125234971 9945359213327987222 5572137614631506964 9210483508153342691 511500378291798990 17978997268363729006 10349391634126305940 18104060895516302563 10299565439857933086 1846509162062803710 2269549941806101478 10097670511787429400 11236581334816740220 17055816208244400501 293899478600655087 2203448734703867488 5236785744416482930 15214646646738797803 16552285175739052694 578866721926094367 700267229307098236 2962404076845504234 15999492128188268818 4458432661463971493 3390514990912545738 2452117507517202343 17318632428103596215 13627404087203711819 10091127699309961086 13913425687415699908 8240141581071352760 9610618185869209216 12666270517242385533 10515504124394322591 3804697698165922299 15771912127232318113 2814091299635426317 2320438976317417566 167
next_genome_id: 10100
next_species_id: 132
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 6, 21], [10, 5, 23], [11, 8, 25], [12, 7, 27]]
  splits: [[0, 5, 10], [1, 6, 9], [3, 8, 11], [4, 7, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.301901363549785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645444131064968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.887674440303875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4843853800493212, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8500619082376419, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.042969094149583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8831646778151828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6461853014545391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5204952240235716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0483274384174712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0036581022281204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9978789112281725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01727489978413088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6206906455828414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2698636880224268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7860088103197188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.8175801151795548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0122125310819965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6740449351862092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13564582709078188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9378000596947971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6248135914616586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6099047465772635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.081708232765149, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4171735254705347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5383839996786737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1942989864788791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7801337002565174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2592986577524155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645444131064968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.855680754890959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7853025372776936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28857319042575014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5372819209394268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.863150810467228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.782788181314693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4843853800493212, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7802515897408401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2592986577524155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8826987895081158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0074804509002617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2168041261931237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24267510225553823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5084627642718267, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7824871952476196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5307892047973444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7203639208122904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2592986577524155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6461853014545391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.307120408969932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.947899965555165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6862117392059532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.748258837986447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1525915781179448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2698636880224268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3247309059200256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.119626682121756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.27063375279056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26117056118831083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13564582709078188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4026585662238471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.736395596260339, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37102776605415877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.547005030136297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23340195432483002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4843853800493212, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.424722843574735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.022974684188931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4543194817561558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7803146698518881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22943035479218166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6085241529961408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8263316218931507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2348119110741655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9329002736001084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3184083842351155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26117056118831083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3154566879989291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13564582709078188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1179348848956343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06154035329484275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0719085632856083, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4171735254705347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7618420767713262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.301901363549785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02341344413390445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.396552141204168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20636987006899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.06153361535274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.27095644045165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4843853800493212, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3754735092918406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26117056118831083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2915830108843745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41332571888226244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6858050803671325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1749901669478962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7505837043081862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0668917237248348, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4171735254705347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24007977647189888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38549424135922955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6740449351862092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13564582709078188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9336510259381287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7023482877313164, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.7356968048949497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1096889991910555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26117056118831083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6740449351862092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7427930040728573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5207657137912982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49475089743254674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2815112611991895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3194965915394541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.64542789456051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4506595823504066, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2592986577524155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.559679055506265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.307120408969932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48394149227594946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8469287070577893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2698636880224268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.248589942886786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6879950372719329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2850700893003059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6740449351862092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.15939183277874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7367938132854006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10638397568529472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.731519440422778, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7373654267980962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9944551918348877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12131702289937442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7967231023376302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6895089754482526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09122785983576087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7254456071166417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3300985164907615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7363517600946929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1682372224877815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6811643455476984, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.259631779020016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7737217547563153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3656283320612697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1752817464582272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8464256294746115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5620354942324832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5398141620980563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2698636880224268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1425810499658193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7320906815475208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3287094910825892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5667391739278969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645444131064968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09116070193775297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4092678690464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6396371949971913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.280949578570935, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.835996175141086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6862420229374476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5533667549138938, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3272228857553516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9050962462002272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645444131064968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.947899965555165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4276910428194896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.748807245676426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.058827440894043, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.537089091763407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.411979656948903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5323588762113007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2795881657048689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2592986577524155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9632130341712335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11297613993392391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5203241624291255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5850482763595666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9870570113059243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3833094977774357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6385624624665707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14296868694674392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6122808233133037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.544679117746862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.301901363549785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7303660151804341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1202890753903967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7809973193312123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.887674440303875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8930811365373387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.118900303564965, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4843853800493212, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0499337526213117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1748405780418354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.799651512014205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6634007693173524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8540640356610344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5346438673018281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.887674440303875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6398348419170885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.031110090700357307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8824139157732076, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1979001223119496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5245260632885045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39291064764823447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.307120408969932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4120964629049173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1923296889164394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.020406557793546914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1561883428699953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6870078577985281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17196373937841458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.793868657378095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.973564497872391, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.301901363549785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8523796128231425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16645444131064968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3057753444791231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.887674440303875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32144692016333676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38187309694877447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7758572373402401, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13481897281285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9497403592204903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.301901363549785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7854082939467497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48726671934050064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.524216103315811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33113930660968116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0964601210625893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7964980361213646, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3235833770216185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4851948926599656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3131601601471314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9357775265523521, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5557107343753396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.396554354141679, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.194164685040814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14127336018721492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.572907324859357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065916848101691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6461853014545391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.307120408969932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2428904424235256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5633564101094093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5068618080390309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9610829876482152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.165529640150698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019439718016418306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3051050679737022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1516533827244884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3110600714037314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.771188744939308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4416211160008165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3236656760268442, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22183429134675556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4828381297833788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.240115473011557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3224754918368484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8775327821155781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.718556533113362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43029098031515456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1652814026436682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33655789047094403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0627427043960367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.58957231677762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.104813832461887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8454016021570114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6341786371706248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5393653777670562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41288742674912915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2644320260315727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03243148621355124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1375302267684195, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4699151960349008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.436191180176447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038130644165285554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.504752487262868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1983522157352569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32867429671942033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6715035707053446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8282241725438555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06424043868901774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7445870336939746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7473878870947193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.927040354871808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2105867686266163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0526914843624504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 9.809641366659294e-05, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6210662465959507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038130644165285554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.005724010591228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5023638575996676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.215102608137283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8418537334330167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8282241725438555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38158295256987973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6124958177982226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6461600271537318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.927040354871808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22183429134675556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1396266666102597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4349100038276635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.240115473011557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.322399739047704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2747839647651502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46544395340777445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6234462045640012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8775327821155781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.718556533113362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.366414497126871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 9.809641366659294e-05, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.198231330184984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2698329733393099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0160741359795693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.637068827870029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32848103638331727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4204049993959955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3224754918368484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1798070696797276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8775327821155781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.4626668317929274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22183429134675556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2093622203408114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4828381297833788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.504752487262868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47219203493008716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08021928881998586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3224754918368484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16981920609628143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.854069282481083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2105867686266163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7008533150564036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 9.809641366659294e-05, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6210662465959507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8349148579215692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038130644165285554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.527862328656258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8878701319210802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.502875661324149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6715035707053446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8282241725438555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38158295256987973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17749324704748282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6304012919120443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.927040354871808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0133094232001947, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1652814026436682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7337841721497923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33655789047094403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0627427043960367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.181653910328096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6341786371706248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4204049993959955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3224754918368484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44279228846682006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2644320260315727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03243148621355124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1375302267684195, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3025286360496677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2125957881606952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 9.809641366659294e-05, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.198231330184984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5745685162970758, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9934679500193623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.181653910328096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4204049993959955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9146570670461145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1798070696797276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3365938192607857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2506083869521696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.380056156378528, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9928187834758324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3065437072212647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8937578283229857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038130644165285554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.240115473011557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.477285226963176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0453737368383007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36213758789291056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9876437158833316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9109328989385794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17749324704748282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9986640840871153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.285176305962274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1652814026436682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7314150144581888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9471866219518721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9408703354182401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.240115473011557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3714903102816452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48225663228244087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2747839647651502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3932828274699336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1475792391212371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7601063151282051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.4626668317929274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03243148621355124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1375302267684195, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16853990042961886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9153784235560596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.198231330184984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.496598558566163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5289974877210267, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6715035707053446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9876437158833316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03888519702184995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2800363996542286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.918733342846457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15959012017457708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.178516266972557, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22183429134675556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.198231330184984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4828381297833788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9587667260231497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.386975309567612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44505849027666883, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7923259495401023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3224754918368484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.978179243727316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8775327821155781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5835912305098034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12123761145202427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9928187834758324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 9.809641366659294e-05, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6210662465959507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007384518121292483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18147703262097256, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.240115473011557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5289974877210267, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00946769144993076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5791505051345345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9876437158833316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14393642504674026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9362438244887277, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.521872438977021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.927040354871808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0526914843624504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23014053818931213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6210662465959507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8000669186361944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03547812068114253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.038130644165285554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.005724010591228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8878701319210802, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.310202076744458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6715035707053446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0473960179279456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5565896986386711, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48680085335698475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17749324704748282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.521872438977021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.139846169337636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2703831829062515, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3977043930020425, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2703820734760134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33655789047094403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.287823498552319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4828381297833788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3468461271490637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.58957231677762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.081826064692507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2419153847057397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5289537977171295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6825104421971961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5915372347098311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5930945488783635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2644320260315727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5763443855333729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1375302267684195, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15579803149778665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27676646935504245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2605987904381228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7686919243291849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20516189298661125, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5061269155342701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9725440257255862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5429397800311626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6855529839607446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6782513710220472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6502492838184264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.658593360762228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5695978382875886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4719269432878488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.435851519279887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.024633166038566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4350511608704847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5008432709987458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17641514584814022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6794616527224873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.482033343679865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9263862274528445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0411205026202098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2167095338098888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5415144247236698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5377287752450792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.250675601278947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2595679399908608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3208446436207102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7300431005189375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5813616989731443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2724326419497322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7686919243291849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6213153012274035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.463297932754701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4185405706949124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2710091935093868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.202124595738303, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8415435289510576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9864052917507191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9000549929193801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20307967310654185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8392579090268888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7621529121507358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1359912906414107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.250675601278947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3208446436207102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7300431005189375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5266124274716617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1497048505927445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9500799467812266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11341711631297485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687499357309778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6576190746047477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2710091935093868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7239168083600953, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5858720903181495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4285536169351147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.530325931138901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5777866228596372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8565338782757731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42871924299575254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6790242983812043, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.012704941706198625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.411314399022506, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7681569127463894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9725440257255862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38884404003859285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5941819444920288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1669513842084611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367544715615295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9468481125500189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6778189557342507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.290615471902891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6538330506208236, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5472577915192532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3208446436207102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5266124274716617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1533505171473402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36808217326969456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8565338782757731, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7525465507300644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4971385917233083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9980971116958317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.993457440131416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5551129483748433, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.012704941706198625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1790406172382615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.657477668897049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7681569127463894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7399678837751504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9523498048941366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.702507452265385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7140134884111247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367544715615295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5287572799472735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5170959700582648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9287550183393192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16479335577448334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1200799382547815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3793415687410888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0006043336594527826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9725440257255862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1395527470550804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33207288050251277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367544715615295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3433780522924197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5170959700582648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5455618214987115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8262065098435754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.737981650515223, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46844452282391025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5061269155342701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5019602332643966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.117905436084057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7276778258250918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45146747538350385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9598544680845724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.657477668897049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.321878428902885, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27725770637949987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5171551976992517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15579803149778665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8531416160717809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27676646935504245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4826838691814921, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7686919243291849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1246007076276996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6071172435518757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20516189298661125, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.448467511236838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5061269155342701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9263862274528445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07210927443492052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13313689511035784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.390247517465083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3281195953957194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.04727140711524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5375774545968162, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8575521086317828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4616724723923373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2504704008274603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6746629293732118, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.031676208019053326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7938315964374054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.602445099529907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27676646935504245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6776335988166682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9450639527060019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.158636398056122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4621942269422057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.259580215060908, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7681569127463894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4812772295000636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7538600360539454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6438359075777061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2482957873104979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9367544715615295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4719269432878488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5170959700582648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6941337336121054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3298912004220957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.350757568359045, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15579803149778665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.751681933494265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8552974211444586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9511615746293475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9926399798229066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2605987904381228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7686919243291849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.100928312901856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5170959700582648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4266662931058032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.619367044897047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2275576348157486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4959406812334604, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8415435289510576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5061269155342701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2797421512200398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07210927443492052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.118299258613182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35842216988906594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5811079445017182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5225239463148832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3281195953957194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3133229899085208, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2991070045470172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.158978475240369, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20962901871076967, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9874237549758067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6122677361876372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48578925168343556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5134512713041284, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5497184445590382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4129036591561117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.28187153341268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2405219987915761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.250675601278947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20516189298661125, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6984804976237136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22904312802558685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2579904737080988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49891529530276557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8811522142958946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08258631081153711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3848563077408347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9888503158929662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3281195953957194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.982807554299109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.690991197555475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2968666509154265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2703526246579644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8415435289510576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9000549929193801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2698915183774777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7339802744584696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20307967310654185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3603314771395967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3048472838489349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12674300370819513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8392579090268888, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194792307045761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.250675601278947, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.538404617934592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.138274364726443, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.613169831506787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4483854685335709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5945297686066535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1457028882053346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1319230150023275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.012672001853878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.740457150747275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5858412265919863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8962567071741119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9151141600128534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34877546397883286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9488879335979152, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3795186595689086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0961770907975597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6599080288649689, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3915095590109623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4440646705559386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8690849984253362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8148172715803041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3671230386198425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6984171647254425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22966032891692145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08791626271679437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.240810785023701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1713737573745813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2870198191470967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9802708773941903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5581179439134217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6615996878033021, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3640022901876243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29913778709218697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6551372934913413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19396461720598646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25205450177247335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0170836071138543, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2686344145289614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.637273098444219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7959028259753029, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1542752065724011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.842108060738249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0587673421122465, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.448561306035809, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2694023635268151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7661286096160231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5305767683664876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.063513899089575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3719588341785938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8226403178422306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9123378954633334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2190684334510196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9763515518177999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6557215673027164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3761914067230196, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8502236779991135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4678263536392979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25730819171486824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.03066611625083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0366330999928524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44923461763422173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19834906813124037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5009339268705086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4888947137556756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6927181918379335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9416577491940834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9055420523931159, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8946522001309496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6021760185966635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6373578987258934, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3094684269226856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23453242839704114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7287185536916224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.463373726058623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1345017295289275, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.438442137511215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4895712968147023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5209985026661228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.007178755102886569, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24022631006543743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.09354795197813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9829336578507757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018628345354327336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5867350885663838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961561810351397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8221538390883669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41049874522949703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5237531545595497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7295788905022732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5775935902867932, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3588556247152752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4169691236523843, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5052541283318621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10806188500658442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7238103582881983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3410977205038178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7797474010021237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3734309286437614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.424958395034728, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4928576273426548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0182591629862483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.625034138409851, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6928605172280704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11259190364314814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24579316010085117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9985399512740045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08038006532885608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5352946443467808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6931933556867956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3900906424593718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.895182161417073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5237653303332777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15530572305223722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15892590062191692, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8121821173673265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.687772970104589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06100735172064198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4803948563138083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4737571526187244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5099223247908826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4719275773033313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25237708403121445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.578723774496309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9408408413378244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27097388347418455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0011652402346811535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2758119780439253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.944463587206603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.438894088916639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33562828618319934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.548968615270713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29080161255185843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7524130957924103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23371513657487825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20152255800504282, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6148545012492703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1373212695485058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9714598867209934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8601426013832791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6151324961703571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.301230683955925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28289469339688667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15345533743639905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8657257098900522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.020169737406956545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2453245605130467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27193111387881685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.340012685658481, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7297868786157383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9292402392678407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.356915106731126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8832775758196532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5486028024821584, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43659713346192186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8121986033821676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.094748002556697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.065782541889693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8203932055882976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20369082346378653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5548698118238067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19541039778977431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6339146611180673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7134215381296736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9599385464488372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3207787841150659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.382217025657533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5407350052395326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4617255791152513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.113978699261979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13920104233210534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3663400693839907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.181501246265434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2632061476261005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7916066064754769, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6092043991143168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2049178894986108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3852751186995241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9814271291584318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6456865259048516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32598249078013464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9070479731122756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.639169747507779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2049178894986108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7038743003640038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.152202828378419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797485129497815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2186679070304036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5897014492994033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1502592338184863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9228483701332695, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2360206940524483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0877529786290108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2765516797403076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7476461261529326, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6417643442731582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0850512317839562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9339594682220531, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4261609351523774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9540189685395906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6245204485422848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2046808500556647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5432617130061839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05391006702655053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15750071644377084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7007317191567173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5422981766777375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7628272472870101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.203519541745071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7855788440126434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6493184364819096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.920557626264983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2049178894986108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0557074785641807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2069369343383398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9891981343086773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2049178894986108, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22941405961468386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
species:
  - id: 84
    best_fitness: 10
    last_improved: 84
    created: 66
    members: [10000, 10001, 10004, 10005, 10007, 10009, 10010, 10011, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10022, 10023, 10025]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.88530694187056, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9512133336415769, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.643897014548408, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.656951329746888, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.23279816362022931, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1405595694246353, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4570185817286505, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1054699927074236, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8203286239116612, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18693688126268154, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6076511648943241, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5377007427405633, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.809593940668345, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.338368438347689, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2820024118845323, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9148275223028688, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.4404717274557317, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.4493077840574093, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.17751284534219702, enabled: true}
  - id: 90
    best_fitness: 10
    last_improved: 87
    created: 69
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1652814026436682, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9744490790353323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.33655789047094403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0627427043960367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.6522859608264133, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.45399660515265416, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.58957231677762, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.104813832461887, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6341786371706248, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.49899574372571054, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7484512258770617, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.7149829491506274, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6453559258597901, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6051099207152876, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9308183383025428, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.2644320260315727, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.03243148621355124, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1375302267684195, enabled: true}
  - id: 110
    best_fitness: 10
    last_improved: 85
    created: 85
    members: [10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0192307212992766, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6222152347121698, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5061269155342701, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5161494291782063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5527753168441876, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.068802961297147, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.0933132453687322, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7877380046235987, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.343599605549143, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8846089076230481, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6170463707043203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.917782935110506, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5950657258220335, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7417772681073754, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8350527033983366, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2718980286281351, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.6120401968734424, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7439824667615076, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.357645070527121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.4024993940926693, enabled: true}
  - id: 124
    best_fitness: 4.7538513845834105
    last_improved: 99
    created: 97
    members: [10064, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.12822764565476513, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6055875528646364, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.44657270230223944, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5662549005706525, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7315114333608737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.23870758779495604, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5785595251938249, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9211200420067804, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5879295255347342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.005337185291157787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.24764012666821145, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10845520798901775, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.961103879007015, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8018716760557064, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4976649849542989, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3507765176592246, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8608476247884798, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9503414251388735, enabled: true}
  - id: 129
    best_fitness: 0.5632719421504
    last_improved: 99
    created: 99
    members: [10003, 10021, 10024, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2791462318681934, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.16834722570739233, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6852282143617603, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.2907613278540437, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1730357162226392, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.490989856757624, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9382414388379531, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9801762529692426, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1038735527551404, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2049178894986108, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7022346385196779, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2490978593533617, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.633302325207395, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.880172983082735, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5500127290240924, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7210921784183226, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8412114870877578, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7941180059287745, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2391989547593543, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7996730964396797, enabled: true}
  - id: 130
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10006, 10008, 10012]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4147948258084093, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35097788282340503, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7383875303873602, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0122125310819965, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6740449351862092, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.13564582709078188, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8353911714142305, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.579684790775298, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9378000596947971, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.27556350889239045, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6248135914616586, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7488842519287882, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6099047465772635, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4717632249257067, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.081708232765149, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9614904323090958, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7963350330054617, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.981402397675953, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4171735254705347, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7098336841608976, enabled: true}
  - id: 131
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10067]
    representative:
      id: 10067
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.79611921364666, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5453027972235065, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6599080288649689, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.4309777199961617, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3915095590109623, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4440646705559386, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6565983435751115, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8690849984253362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8148172715803041, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0021115929192675464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3671230386198425, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.09828891307439541, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6364343341767786, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6984171647254425, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.22966032891692145, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08791626271679437, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.700650798540362, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2002031667348803, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.463331964953198, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1642454240444566, enabled: true}
champion:
  fitness: 10
  generation: 12
  genome:
    id: 1213
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7824196566537412, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3552487451483302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3494419226235088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4960302604251363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7168464224520413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.050009609089987375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21525060224813478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6930465125794798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47981515730088686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19626882596247558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34943448124530085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38040767374069384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5234530235944787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4874715337452069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2575311986572442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9180838690230047, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41714709634261776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19086258401910294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8233139504643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1345355783735367, enabled: true}
history:
  - [0, 2.3445073055965406, 0.03142463015963852, 0.24563054230299114, 0, 92, 3, 6, 20, 0]
  - [1, 5.8112413615221605, 0.15042635020297854, 0.7740829893834963, 0, 155, 3, 6, 20, 0]
  - [2, 5.8112413615221605, 0.11001580473381081, 0.7406848269288951, 0, 200, 6, 6, 20, 0]
  - [3, 5.8112413615221605, 0.20953505123830174, 0.8580785738732865, 0, 300, 8, 6, 20, 0]
  - [4, 8.851451495268869, 0.6614933506759467, 1.714798894108583, 0, 464, 7, 6, 20, 0]
  - [5, 8.851451495268869, 0.7763351232805173, 1.5725144431448874, 0, 500, 6, 6, 20, 0]
  - [6, 8.851451495268869, 0.6907237730523711, 1.579536509774809, 0, 607, 7, 6, 20, 0]
  - [7, 8.851451495268869, 1.1558583138138336, 2.16060093279753, 0, 700, 7, 6, 20, 0]
  - [8, 8.907767635290071, 1.1477282544167418, 2.2135038716117825, 0, 813, 6, 6, 20, 0]
  - [9, 8.907767635290071, 0.9002880150767745, 2.0536021738894474, 0, 900, 4, 6, 20, 0]
  - [10, 8.907767635290071, 1.1314562156588976, 2.267777526397745, 0, 1000, 4, 6, 20.01, 0.01]
  - [11, 8.907767635290071, 1.3397960885779088, 2.3824455450207904, 0, 1100, 5, 6, 20, 0]
  - [12, 10, 1.5908935985484747, 2.797552678305078, 0, 1213, 5, 6, 20, 0]
  - [13, 10, 1.5496507359993634, 2.55551384714905, 0, 1300, 7, 6, 20, 0]
  - [14, 10, 1.7919084822410962, 2.9012511186438608, 0, 1447, 7, 6, 20, 0]
  - [15, 10, 1.5102988226302048, 2.530808212305326, 0, 1507, 7, 6, 20, 0]
  - [16, 10, 1.6285970259885565, 2.6594022794670367, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.1262073837549254, 2.0630952504141273, 0, 1710, 6, 6, 20, 0]
  - [18, 10, 1.3813445368979658, 2.7660726148569372, 0, 1845, 6, 6, 20, 0]
  - [19, 10, 1.0921742272675954, 2.3494921635642645, 0, 1914, 6, 6, 20, 0]
  - [20, 10, 1.295621362398556, 2.3477612093596845, 0, 2012, 7, 6, 20, 0]
  - [21, 10, 1.5198301886984062, 2.7710362640468844, 0, 2117, 7, 6, 20, 0]
  - [22, 10, 1.6302500416401515, 2.5542797121073533, 0, 2208, 7, 6, 20, 0]
  - [23, 10, 1.5743348323936859, 2.7268269045882256, 0, 2319, 7, 6, 20, 0]
  - [24, 10, 1.305248937981653, 2.6519815921413126, 0, 2412, 10, 6, 20, 0]
  - [25, 10, 1.5344107265023368, 2.54951626417053, 0, 2512, 11, 6, 20, 0]
  - [26, 10, 1.8549114674960723, 2.667819061587029, 0, 2600, 11, 6, 20, 0]
  - [27, 10, 1.3041106155232387, 2.4548022365755005, 0, 2711, 10, 6, 20, 0]
  - [28, 10, 1.994718675044603, 3.1512388100913076, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 1.7578510995313632, 2.6243252908660346, 0, 2900, 11, 6, 20, 0]
  - [30, 10, 2.0015689726077976, 2.795456204817811, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 1.9488459828776954, 2.7810766471540957, 0, 3100, 11, 6, 20, 0]
  - [32, 10, 1.406562477150627, 2.4422330261606673, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 1.5843098432157057, 2.5668005770523292, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 1.5212510994594584, 2.459029458203643, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 1.6982796515711107, 2.6266527302076224, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.7840742467686068, 2.6970052691172093, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.6923694618259577, 2.7266655704098572, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.5839454503148198, 2.4940364740718253, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.4454480562844865, 2.351120297861731, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.5020209430875693, 2.344593267342212, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.3827256172457558, 2.291524958666101, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.76266279148505, 2.72138700734992, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 1.5539931937887093, 2.4582290262362374, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.7802547075113382, 2.7825056026997865, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 1.632049496791198, 2.8096217413119438, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.762551364722131, 2.5589817950451357, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 1.708261060312503, 2.5559179189530834, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.2945716012945394, 2.3861909629944114, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 1.7617461069478377, 2.918562384802911, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.7890912582737843, 2.6869160247602504, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 1.117306254769583, 2.0408464748932498, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 1.8659126493508176, 2.8896072730437465, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 1.7831517251410913, 2.7100109070975935, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 1.4377744364341987, 2.4641672473446934, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.8195512374583829, 2.7691029627468122, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.6584713855612996, 2.697895361684742, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 1.4359153071924053, 2.4489798084106527, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.375971174571715, 2.485112367600879, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 1.4310932676952397, 2.632846521373261, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 1.5214217008006365, 2.812660439779218, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.6407986052084431, 2.503092870642409, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 1.6725664323042329, 2.6009725930353635, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.3832827700585366, 2.7441952821609648, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.4999953362110816, 2.592322593622964, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 1.5731585075444028, 2.617767283528986, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.5108239054893084, 2.6812715112151277, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 1.9728214314826107, 2.7379593081555176, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.8209125803843835, 2.7983166136553668, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.6503827755865936, 2.602032298110857, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 1.7648044210547784, 2.640866517660457, 0, 7000, 13, 6, 20.01, 0.01]
  - [71, 10, 1.428160552890137, 2.345801005673844, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.625897524530826, 2.497517768062313, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 2.0308409286166467, 2.920281531423201, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.2440171204224613, 3.0111659409420777, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 1.554211886661072, 2.729020557067549, 0, 7503, 12, 6, 20, 0]
  - [76, 10, 2.0409674362916155, 2.875245528619718, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.0524087042168735, 2.92818923007872, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 2.209669181374393, 3.039378531515854, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.1811258296752705, 2.855765479278976, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 1.963953364168382, 2.870207863476722, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.22481669259376, 3.0294017838767386, 0, 8100, 6, 6, 20.01, 0.01]
  - [82, 10, 2.2885115985962314, 2.8968376682689705, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 2.0198018508103712, 2.722443335238472, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.1779684156712404, 3.0459914021489847, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 1.810867874630684, 2.8386787336398345, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 2.1712940508646565, 3.031280153656009, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 2.4117553905174884, 3.0085862545091775, 0, 8710, 9, 6, 20, 0]
  - [88, 10, 2.014302901501138, 3.135595813323973, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.312711823041154, 2.969379904867082, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 2.012187057130738, 2.818183586843911, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 2.536446670023956, 3.015041788135559, 0, 9100, 8, 6, 20, 0]
  - [92, 10, 1.886904894831513, 2.7650906652778953, 0, 9200, 8, 6, 20.01, 0.01]
  - [93, 10, 1.9086173574606764, 2.665959938416811, 0, 9300, 9, 6, 20.01, 0.01]
  - [94, 10, 1.8450572418837046, 2.494925534515185, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.2381153473598334, 2.555512530308948, 0, 9500, 8, 6, 20, 0]
  - [96, 10, 2.27385079585548, 2.955706484615983, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 1.9232211078243124, 2.735109817536128, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.1520978811215645, 2.6414911436978774, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 1.7101556795293928, 2.5037884660639507, 0, 9900, 7, 6, 20, 0]
# checksum b49e96e6ef40fa69
