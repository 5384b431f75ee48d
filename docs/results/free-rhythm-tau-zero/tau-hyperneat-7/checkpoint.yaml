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

rng: 4349845743325114168 2756299785826243465 15463705402943088401 4651400083097713854 11469906995522304868 7592074294093568229 10062665747745328845 12175712880184239007 11999626918794395994 5939961513687980274 3056866457851968619 9290392834051202644 1675752605620174222 4232079087423935421 10836454654207187841 9344805208809095493 1813049187161502175 13793420771786735476 16087427371651096139 13365010039982943931 13623062155934060568 9857881586224406344 18068683521119936243 7546862565513928401 15893539869689154507 472161555208499818 9915174822706903664 1766826813305771022 11162471296316269304 4053853437058780194 10458918518878855329 16886817380091919905 16064065440843684193 11364940942157256278 7353400924308876501 2987854178081131063 8411623461162532574 11437444058977910896 7125084477178177533 4717212899804248866 7502053421714890153 10983295134866921282 17888451173423412798 10679848367185176545 14264289801224928845 8768165930722811194 2852020557831679480 4596060491906836431 18253940981235440882 17521026457329027801 2324696827969242819 13063466737531223344 9184672697436740345 5515077602364208198 14252643305296281432 2574572456765582432 17415994095179433914 18371910926410872816 9177018636428959324 9478368880923021740 17818349756710824401 5269347656788919244 4316989050141653712 8870966817814146702 12340685528916056291 15089818276941691184 17970228432081010931 14777869073649834429 7815909863660452744 3918423288090830304 15573678073039856775 12848336243150438835 13510971302505942085 17602367317418931859 7976325218390420561 619549903379504329 13708954920264197620 85449050136445092 16084589213965465712 8725518948379724296 3380077226904394212 4426851734270440620 5078655037988114172 9616419096226663875 13817312279117657615 14922544183992269147 18019839353937754933 1769149392277560296 288367781463038342 9703265520183720045 12039953495895346455 18041240163749751102 17878672483432219571 4305084945283971026 16532575465310945684 10077580072631007803 14961112813326260424 12696673245425194925 3003371030363132453 9643096787467209357 4343934261686916024 6388737833893915940 14374275598389325786 7635557467477448726 2564249176443672760 4726827916379749185 12975312992614140714 2948309113963161791 8871436997832720201 2801069707764728016 12435694439362535466 10247419956650407141 8093156012818974230 9537508582932594508 2328009113899986190 8344667654783073598 2290738141894754920 4632967839018137118 14553774273737942865 16704890652559420842 879705073503450257 15651951886540099135 7765589525772382668 6634269207410526196 16008617832073810786 6181247629236151995 17774996326212460376 6665347676713347634 13670066774885377334 17237185486993467317 12992394212908741410 15035789838444572070 13020028044420095320 3238224117243686909 11965201503624794738 16777212519656046646 16051122191598406653 10953055411110277427 18358600760962884851 15612619857921104042 8397743225473394886 3327563362996405020 8768799776507708886 4817740245236418415 8665918836313994383 9165559143734889690 13762920178532178199 4707415041244140274 10353308216535707599 405254236955243059 11288484493701519899 686330474539019779 9901118930199652436 16855936369699605723 18163166521535175415 13823446202288828775 10587350182622051954 15029229149674189849 18199247775661820927 14391777790842032406 16364198006481342910 10090458157971766198 17447526162718009066 14923878628346784335 8883020174518262383 17614934297449965485 10012186028525414121 6047698650170090056 9010111324215078701 725700927121967555 6390719745531330867 13086073267192866669 944322075718832085 9074214676683068133 6253194075235812076 15411517319416244403 4964696040568966123 17181287983220723707 14562966925421525442 48231854596580979 13043591725458961114 6036417250078848365 5618474106753607936 17614717591232215204 14209242734149165039 1094601424732857 3525415156954649951 4392800836192024947 12861329698556971723 5458981267920680535 15576828715928203028 10172184897638791465 9371847214411660996 17823064003786733501 3271594728562017102 4740508245099191943 10325874609176062116 3114243349867698832 2407393497131919653 10294831178571138915 17082990007673551739 17509237307815391730 889119199692935793 11416865883018830459 13151872971603510439 5207618464869425493 1098148772728163684 14705139860899056074 16851215558407710833 14801180299674083485 752017557427928632 7915109088923481746 7478950128283062101 7369478951393804455 14181694385085052626 15452198742006575769 3300309425926316622 6577223448149759096 14043880797076057134 451412481351819130 4030024252315357994 11942181316928814509 1792161810200768128 4512049265236631225 12028316210541545990 14172136160574919861 17191033072049016691 13024138885941527596 12696000035448953145 11775477611386341459 13860479573577846470 6371280148662595464 1360348948583513579 7810495950307713288 6499444189254305571 1632024349007495530 3661473967176941116 266047242243322969 1639776735707753618 7883935893745501261 2879619929446484919 11126193113745753752 620468956135799438 13661675335886175734 9918444413094367229 8807494675215948908 16518588073998725359 9477440378787252506 14959563845272621258 1036285453488585021 1000227098457496649 17962832956413091467 12177525516189343135 15602587457838660483 14723073100184266781 16721971371778898759 14372461372142252896 10243223826719867069 7592466129307376075 14467768893546536098 1782405930656110146 10120540430908559337 13150941134523421220 1351186669218158410 16897642009671854017 16113856135811241551 12663533692812229680 1212310834735314018 266624061278883142 17644812469803621899 10964470021126484431 18443169984062972405 5129800353716829385 76372200505314033 13364872279713928599 18076205600691631109 6523988172149538883 12385581515738073125 3601989969462637144 18117496412865334836 10654237084162481654 2640051710327533215 10312437996746703070 15512743501467627519 4435065699195271242 3585141846018899518 15374134143674708616 2632611082795124319 4234159870513493124 8976377681485607932 12073481145617206238 6651610203754390223 2717782326256842609 5491664344826161358 17295896812366685705 5964640674543272912 2424889004325422749 157346203944981148 18305337133365292956 436610875256296606 7382746036789494148 1296819300472359600 2550962801648928602 14358448192933503133 9960478159701643439 16592676439163834442 1823778381957833807 562399009256001121 11605452673091350709 14449115529159514247 10538322733102106673 14727917345845823227 208
next_genome_id: 10100
next_species_id: 162
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 14, 30], [9, 8, 21], [10, 6, 23], [11, 7, 25], [12, 6, 27], [13, 7, 29], [14, 8, 31], [15, 5, 33], [16, 7, 35]]
  splits: [[0, 7, 16], [1, 5, 15], [1, 6, 12], [2, 6, 10], [3, 7, 13], [3, 8, 9], [4, 7, 11], [4, 8, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024288810249991775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4559020410934784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.846112399131224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3379564584413767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00753212087824684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.146819949797209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16892809833761283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.643441654997014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27784996416980423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8457517451224161, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33930108370685125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9739411344850866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21538253661043516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2848177671798529, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.496705787308421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9237071367785123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2463470239489639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.643441654997014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27784996416980423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33930108370685125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35397176783902606, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.3006681338686032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024288810249991775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2894563139330377, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010007208937138135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23604871555456805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024288810249991775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18815640730656547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8926254865878053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0487043444914597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6799790647250119, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.260972904323921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9033122020555528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0519597097757873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4603906509112375, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5354965485884622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4559020410934784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3356895087707397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4419764314944556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5561224733587071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18354058389023975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33930108370685125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21538253661043516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7590431555963404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4559020410934784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0838497172125925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9013224153520906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0578392970323034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.849781584289835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.643441654997014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33930108370685125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24156279558895669, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.2584286287803845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.444519559842852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8034027081485344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3416647822413816, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2803556004911352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0838497172125925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6542914446637944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0578392970323034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714662866696811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7857948521068705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42302455298570824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0680314359988803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5331862544910309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2066218637301063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.713255385477782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.539173966336835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44767777153607263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714662866696811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42302455298570824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2098251536871526, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6051362082795638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5331862544910309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33930108370685125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2066218637301063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21538253661043516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5271124518748707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44246758530471375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3935586696834177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5103817537457304, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2876911954953334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2550032384291634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024288810249991775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4237123377951828, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7029799066417837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2394434828933225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6411624001078207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928166844138872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0410915997052483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.075706613969032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4517233036809389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8926254865878053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4122684400584795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.024288810249991775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5994397333102323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4860455354802753, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4915645525670721, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100902067467126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.179104732885401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.541003715464916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40344840159477324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.146819949797209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.028953775153280847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6095781178587358, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27784996416980423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1466535988589388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31278265772516695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4711245325055775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21538253661043516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2894563139330377, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111649201843061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8729847694105213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3679838826953373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44530012822284426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3934632153053725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4923453691106642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4517233036809389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5713430486542388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.699967039804971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0838497172125925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0578392970323034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7115307808718168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0323263719445441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0047863900282508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33719961318298886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2066218637301063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.444519559842852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4451298335026699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2803556004911352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0838497172125925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.905924079125334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.714662866696811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42302455298570824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5331862544910309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.005571600789977094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8580884305487344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.444519559842852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8235746009261029, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2803556004911352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0838497172125925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03952562453551289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7747648985286326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431549803973098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9839874938149034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8591399938396385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2066218637301063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1608125670810352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4553253849651813, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2532431484743283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6902579363407688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2533704474486589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4925627691353025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1543903427018312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7111886922340442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2114763695827975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6166724943129893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.076141129724596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.481481963018556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9374145314235208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.025577057617577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.671073424872279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3204004858331082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8591059755269563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7136835128282505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.377143714249553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9001891741184056, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5260540507967504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8391647647939129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.015146586906739756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.318374639628625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.028359004008583877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9824988016062015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6103701465649498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15416206859434634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9178212666694002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6426828808378658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7894496058933651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063419237632151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09342426978082585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5258297808839674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7850026683452056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.053242706700397074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9640737077676085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12767251806717306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0394429626557227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4441283906179867, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.991219917888186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16437194252688836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6221788865901483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4569979128993977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.057680826325295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34424108457945113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44656855256932687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7368696846557397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4354467216835305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.781917047231528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.818645082941069, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19321791972946856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6414318786826667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44834050416465876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44872202512267056, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3467382680381275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5052731652751747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.446708351241415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3831964277379966, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5958626593294017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4238259755362834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4853344077868105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7501130343954079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5038313903168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3567392678208954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.570641323653123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.735915143067173, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09302587841782506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6109399180031114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.925673091799974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19980075194576366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3693688666908441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.121848779190741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.183292608793151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.037734275738844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26177769387480154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3183406861926137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.832404622113417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3621047686165827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14471693666801033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4706026302301307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4315945340576053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.060208590099853465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7029479628402415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45242555896884884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2502013093439528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0432675873681774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9199022271249517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04480969029031279, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3527610878343357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1124704172296098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1171783366075667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26177769387480154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3183406861926137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.832404622113417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3621047686165827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14471693666801033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4706026302301307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4315945340576053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26463198092384377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7029479628402415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34764715147129416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9356338425754214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.949723358951402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9199022271249517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04480969029031279, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3527610878343357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4887775241984857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8168431708441393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03481006280483542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7360039386026589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.832404622113417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11516467167767624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5001281043286938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7250399989182801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4315945340576053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.060208590099853465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7029479628402415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7691333626127548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2502013093439528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0432675873681774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9199022271249517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.048455006909139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3527610878343357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1124704172296098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1171783366075667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1598800883630571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3183406861926137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.166782076865461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3621047686165827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14471693666801033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9996870607327686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4315945340576053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.060208590099853465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2615419554780242, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45242555896884884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6123263603749894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4342968779722745, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2934617158887582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06400140634352437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3527610878343357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9327741590335694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1171783366075667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8095207351441007, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26177769387480154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.928825314739842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.832404622113417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3621047686165827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5001281043286938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7250399989182801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2230548463414492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5470561276246712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0577787778758343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7691333626127548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2502013093439528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9398920269640332, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0308841785359024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.048455006909139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6027984739621036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.123377223813671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1171783366075667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21479404099588428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3183406861926137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5697754569241942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2949614500567148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3621047686165827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23626518730357637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9082855197988897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2230548463414492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.060208590099853465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7691333626127548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0308841785359024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.048455006909139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6010776130042442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1171783366075667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5400494568890555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8367232219932899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2614368994778683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162493844161346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1445145059568766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482484114719667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4932914771859125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2815922448224497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15266268209772535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9346474510845817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5851943501968989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.269338253742333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5241049438972304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.368321885690519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.191203110937444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.749124600095985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020832129137174527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8102572777792934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018816415759213556, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5400494568890555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8367232219932899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2614368994778683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162493844161346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1445145059568766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482484114719667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4932914771859125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2815922448224497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15266268209772535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9346474510845817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5851943501968989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.269338253742333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5241049438972304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.368321885690519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.191203110937444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0247114775637627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020832129137174527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8102572777792934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018816415759213556, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.033064433899874235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8367232219932899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22523909562283068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22504259901653467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6924999656455624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1868660080185014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5823305364240188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.126222438909765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5637996034499086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910352520685717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8405191506439734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.500767770333706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3172206511500183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.144928509250814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.191203110937444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3485051361020415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020832129137174527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8102572777792934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018816415759213556, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6314814142070009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8477305459932916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34296410954381273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0936592177730355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1445145059568766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8284196455697963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5823305364240188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.126222438909765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2185395046703058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0101513587554387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4139899957772275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.186774057524944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5241049438972304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9894222801931873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.191203110937444, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.559192520485116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6584525632660958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17193201667283198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.018816415759213556, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1339199404191866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8477305459932916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7667486638904031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0776406906817442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1445145059568766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482484114719667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.87853554927949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5007618193052374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15266268209772535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1465816017429966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5851943501968989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.11756892320698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5241049438972304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0783758050307606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8164327686449765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3259665726371117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050797777000123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2366285787303806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9651348236751998, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7756855101067193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8292870676515923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2614368994778683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3162493844161346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4951055181108104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6482484114719667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6925433622543118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2815922448224497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05194483815793695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9346474510845817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5851943501968989, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.342480194743859, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5241049438972304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.368321885690519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12981513321496113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.749124600095985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.797199917680338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020832129137174527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8102572777792934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03800351106280875, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3669988337823207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.219478474419957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9955462011012816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2554599844977401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5001283259855196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9485214310946093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03851995330095014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7711859246501032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.139917103566367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8021077910575508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2037268783384344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.527180643760398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5291533537599934, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8440560232864223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.680029862250873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4573176780474966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6653653799930184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.067421093709371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9074430011186423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.863480347949341, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07943571859330303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11300054334390428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1051578927179122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9917535986615346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.116561315219967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2336735847636695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04313655735652766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8973631472747043, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32475994520055607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8997032501363438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9955462011012816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2554599844977401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5001283259855196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9485214310946093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.443571393520945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03851995330095014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7711859246501032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.139917103566367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8021077910575508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6681252394413917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.527180643760398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19843650361244608, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5291533537599934, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3669988337823207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8906515595929556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9955462011012816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2554599844977401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10821888488185127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.933815402450293, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9485214310946093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03851995330095014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.502793278979534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.139917103566367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8021077910575508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2037268783384344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.399153032013505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5291533537599934, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3669988337823207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.219478474419957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4573176780474966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6653653799930184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.067421093709371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.123243290371458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9074430011186423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07943571859330303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11300054334390428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7135486787362106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2531938002569938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7626471074024854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8973631472747043, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3669988337823207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8371342071921486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9955462011012816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6653653799930184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5001283259855196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0058896676831894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9074430011186423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03851995330095014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3320614761511402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.139917103566367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0361155380022142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2037268783384344, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.527180643760398, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24524727262865964, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8371385520308299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7943528978427072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9955462011012816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2554599844977401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8673322180708376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5001283259855196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9074430011186423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4774376919227042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7711859246501032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8613950700161885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.458715282613099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.116561315219967, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.939220087715641, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.5341616648936336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08963689844191464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3874712217044067, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8003824304814615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19919909578523565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3228930582767773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4453905221789445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2744602437711605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3697069274444849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.375157600801245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.952712575540276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0033047636532250735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7019729176836238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0146384896093692, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2932253292875254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4724221742862368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19919909578523565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9623925211229012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.331063737927652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2744602437711605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0421992506679603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.375157600801245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.952712575540276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0033047636532250735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7019729176836238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9159951359489615, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8003824304814615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15468178493288237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3228930582767773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37297418962419926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2744602437711605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9394088537244949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.375157600801245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.952712575540276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0033047636532250735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6208502011449489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7980794070917598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0146384896093692, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.338408716222625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7211200787229971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.044909194842247535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1229066674363537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7659582446170861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6179479622827221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35775466444543097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.645621582061896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8016154081005908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.9135983488634962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8024794807218889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2089262432819563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.563725412467859, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9102228256977252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4154791118540797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7869658095454929, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8003824304814615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12207902672888954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3228930582767773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4453905221789445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.849548017049797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.919876977648373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5394860518630527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.952712575540276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2007108335799705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7019729176836238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.946357060622501, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7211200787229971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19919909578523565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.789182636423819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1351751095038027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6681622425268554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0967772042728342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03410708115178962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3697069274444849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8016154081005908, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.952712575540276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0033047636532250735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.895652557994321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7019729176836238, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5438666666040382, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7605077971991392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23806129121675806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3228930582767773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4453905221789445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03410708115178962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3697069274444849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.375157600801245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.256421830344723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9802641742639965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.41384892853477084, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6090476554376841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4154791118540797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0146384896093692, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9575004993654066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.870167321947491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19919909578523565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0194093923194574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5877418919557043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.709344880022231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32353297819202764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.645621582061896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9406704433233712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28443162085060747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0033047636532250735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.233353473961598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4154791118540797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0146384896093692, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4071691497621845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22793616080371581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21349793289337932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1462665573977347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8716611089704066, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.666156035822935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.435347707914686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.495697666604813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4834591761442275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.171253097532528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4016287722103034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.130152749170378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.205153914419153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1743013044069168, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3579508911252782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9438901872446024, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27853802225897195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9277952212507212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8798345024038623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.381369336681822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18720996040818333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9922870485963331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0725399732906118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.827226103846605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3579508911252782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4775979754324027, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8491756384528184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7137038967282576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48770574220945306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4882603517553592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3005055665043121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05012481798890356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8716611089704066, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27853802225897195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4864224807462678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.291392903438966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5789905438031675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43436445356667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3005055665043121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04808163716303526, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12191522298026636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4071691497621845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.564452982283937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22793616080371581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6474189248291446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0348336043205513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5862196274736485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9049434557741585, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6166169362788736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8716611089704066, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6391383201661613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2765733938695474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22793616080371581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5617806134608458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2317071449288053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8239039352919597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21349793289337932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2209467926760074, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04808163716303526, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.042667467715876164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3056024011523777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.734232613588844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.926557235333233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4397811983233487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18720996040818333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5445716557767426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9068404055134599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3005055665043121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04808163716303526, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06470188651117958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.505260008737894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2639514284379414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2923791357611747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9993241081497664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.337076562832415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748430674415547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.926557235333233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7282581029380353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0077406566605125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3234816125116997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16260147160997657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8918143635383275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04808163716303526, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.666156035822935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27853802225897195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2639514284379414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.171253097532528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4589472207321625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0943268921559888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6886852619152752, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7504756980830123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3684509838345924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04258931946283151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43436445356667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3579508911252782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4775979754324027, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.666156035822935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27853802225897195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3648372540926998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.171253097532528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1711553704512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5789905438031675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46278537228656746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40199373081458883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1462665573977347, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4775979754324027, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4386967237776795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4071691497621845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6758774658366724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.5198885943106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0016333134740514343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22793616080371581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8173967356368121, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48789013164507805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04946870248055768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8716611089704066, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9444325306869328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.350990685203005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37317660285807674, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.827937531250159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9444325306869328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9087454598339861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5866903692444034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8822831091376698, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.015324931805968278, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17534215658131908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.3153783492755915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3442325112439184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012046303607042286, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.129066897308408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5630936106504418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.00919270824905527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 8, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.279663772857103, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2740997046303738, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28079669128334717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9914990922434679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04132497069975946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.732117055803708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29384640037978227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1558048735826697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.02252921085990045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4096177735454747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.3153783492755915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8192075951496759, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012046303607042286, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33192997999208534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8346741160673288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7913802920980735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10117482810161021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44345001343158935, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9526587730742895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.350990685203005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012046303607042286, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1130255347979734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9363948380893932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9143456671434078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27087622480239426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6157743858303855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2100671041807054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.67506969990152, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2794276662411669, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443849084403434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37317660285807674, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6860711385492726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9444325306869328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8729687042443518, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2863365401815541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6279985133203456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.3153783492755915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3243887845384749, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012046303607042286, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9444325306869328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6288253460858724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7450894998402366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3753431220719028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4828215138580658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.872532063756258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.350990685203005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0849139469456015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7430800070236683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37317660285807674, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37362970681279584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.462475156472201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.018438311851108474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.750202916656082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0055974172457978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.110567563780678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5944028256602156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9385555778481146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.49217086742785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8907555978232105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0012046303607042286, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9444325306869328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9363948380893932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3810874733201237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27087622480239426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3723269853555404, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2103610169511013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 8, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6443849084403434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37317660285807674, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3910823587950567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2046707504094358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15068765675879064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34795153398425527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6662066005708132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10795777483172184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5790623568474595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.885721812077416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22387282654262364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.568713548872901, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4560406444053954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37317660285807674, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42923431057532424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7288184801294213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5029366361060265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5870129207395953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6633102796506092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6247590401366176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0365761088162033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3712187922717454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21990163851724812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4848819614559414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9996253950034295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.651210602432752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3242513327931742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23351123259310397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8439520568389136, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.34063647281478593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33372011256051975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33117480860848963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27815875087722236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7624334069240586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2754985229871705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5029366361060265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7981268112443933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31532239639674847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18512527267032286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13200047404110482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09278571767099927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.458545002718552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08009008934191453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5193376902874633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26175474415763406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4848819614559414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7876880051218077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0046882370555563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6594096433474994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7623924834936409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3242513327931742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4162579356757935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3684136453765765, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9713009385312625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8991012611542284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0620537782409003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6134801831424985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246905829000864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27815875087722236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.00498013515455864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34659793288113666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9219967343947575, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15548476473800826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9713009385312625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33372011256051975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27815875087722236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38074729717372197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36801873035574484, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5029366361060265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5870129207395953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7156545949122124, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1469432651138955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7277078427863719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6134801831424985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4848819614559414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5670653477605666, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1730326072169017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6511556363122772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23351123259310397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8198456678081154, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42923431057532424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7288184801294213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.097695724913831, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3532004667946738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6562555160923575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.041857452360015, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.062319609129120046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4848840969780927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42923431057532424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246905829000864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15533510848581136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.928783153894908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8653533084010188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5029366361060265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.019764305068428634, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31532239639674847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.11452856478222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6134801831424985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5249957838672115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.220596828345193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23351123259310397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8198456678081154, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9713009385312625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33372011256051975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.995893208037371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246905829000864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27815875087722236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3827763357744915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8979411283734529, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8562703461300734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5052365869948483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4402650412526468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06050226702426881, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4468642440450135, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1175179566314726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8911858790989569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5443576451676584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06314540115149253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.246905829000864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27815875087722236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7692781624995179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9080458126004753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7626695389215267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6353807377941267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48702181093712843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2635526399010492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48901799250673256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.012985991687197385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6789210786741657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33372011256051975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2738266101763248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0911824314251386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.208877883786352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7239132701728186, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5029366361060265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6206920062378694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31532239639674847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36258552905836294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26158720843913236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.730309154554067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20231702304566185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4484826503406778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47260687032464643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9739746383795365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20220578288764823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9405054725867297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0830090856037136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.43014259062676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.92329708919462, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5615368179936886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7754705852709745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847865831162256, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2050650440175686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7761646818184262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26158720843913236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.249035862278591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5473305334630421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7031083760520267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8231668614409506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4119282197934046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8481677059159776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.32382622096006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0568146925315203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36470427261142757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.113796169773217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847865831162256, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7761646818184262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26158720843913236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.29301374653505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2699375396528985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9252629218313653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.448400849635261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.5818292052452145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4119282197934046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8481677059159776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.43014259062676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1279244285183108, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6244253297950425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7754705852709745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847865831162256, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16117360274208803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5914747463409404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.036774475655689476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.249035862278591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5473305334630421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1748684003422523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9739746383795365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1384187111335698, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4040196112629188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8481677059159776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2985817667267827, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7754705852709745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8641438153193137, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27906207642741265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19056925952836062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7761646818184262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9623035666411837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.249035862278591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1318963980708468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9739746383795365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4119282197934046, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2223932664104535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8481677059159776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.43014259062676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8306207086678838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847865831162256, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0857491419728635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26158720843913236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.249035862278591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20854599003685648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9739746383795365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.935340086509177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.343859468758527, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8481677059159776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.43014259062676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7184024546484302, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4787365280361982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.875487802019776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22934033082748578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7754705852709745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2847865831162256, enabled: true}
species:
  - id: 25
    best_fitness: 10
    last_improved: 48
    created: 17
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0635197416753517, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4559020410934784, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3941950346989736, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3710361629335084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.695933884838809, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.36410193993591994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5755623107155832, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4358302609585563, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7547896067633524, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3264912661036208, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3782987749876243, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.242327737339467, enabled: true}
  - id: 112
    best_fitness: 8.337965316349973
    last_improved: 88
    created: 67
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0872448550667384, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7484915413340967, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.36308209172790207, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2150700473932432, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.1659737600196762, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7189586213783936, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.705063693744923, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6134344909013958, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.713017964352003, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.031563373973141184, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2261170004587345, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.19206638187428887, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.6349350128846796, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9436072185191047, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.007437703984960686, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5262050610715021, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6400360641075054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6084386334518992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.32233066412460504, enabled: true}
  - id: 116
    best_fitness: 3.172380256186531
    last_improved: 90
    created: 71
    members: [10031, 10032, 10033, 10034, 10035, 10036]
    representative:
      id: 9937
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.26177769387480154, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4335221634961663, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.832404622113417, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9522072261837162, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7750112863716051, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.14471693666801033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.156042087175388, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4315945340576053, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.060208590099853465, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7029479628402415, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2362412277688655, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2502013093439528, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5554163983299645, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.507274549020135, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.04480969029031279, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.043634875698371545, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1124704172296098, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.020496379307820833, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.517835540025037, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.05002282100641775, enabled: true}
  - id: 129
    best_fitness: 1.6898265817498626
    last_improved: 86
    created: 82
    members: [10037, 10038, 10039, 10040, 10041, 10042]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0192100131982345, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8367232219932899, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5654289197927328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6087952777650087, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1445145059568766, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8284196455697963, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5823305364240188, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2815922448224497, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.15266268209772535, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9346474510845817, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1059246748074862, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.269338253742333, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3172206511500183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.368321885690519, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.191203110937444, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.928407406416349, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.9318927059971118, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7547897781554398, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8102572777792934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.018816415759213556, enabled: true}
  - id: 131
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 84
    members: [10043, 10044, 10045, 10046, 10047, 10048, 10049]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3669988337823207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.219478474419957, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4573176780474966, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6653653799930184, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7815720144287752, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1913405932149175, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.14933167289826, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.067421093709371, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6990014940606253, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9074430011186423, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7406794590875136, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.07943571859330303, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11300054334390428, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8613950700161885, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9917535986615346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.116561315219967, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.34149062327184065, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.527180643760398, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.17992660953202733, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8973631472747043, enabled: true}
  - id: 138
    best_fitness: 2.052983939034478
    last_improved: 99
    created: 87
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.817493498113752, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7211200787229971, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6965237081208853, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8965053319784682, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4204259075676893, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.439003212743814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5877418919557043, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6179479622827221, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6560635108107767, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6167196250283139, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.25901366534597625, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.9135983488634962, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4767391007927479, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.681520363694457, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9875219040737571, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 4.879008104668802, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5386546233510927, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.032900609578338125, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8404718903158998, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0146384896093692, enabled: true}
  - id: 139
    best_fitness: 8.337965316349973
    last_improved: 99
    created: 88
    members: [10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.42041475527740063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.15463028975932613, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46677970493385285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.07563326019408728, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8851787794669002, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5989107929531743, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4798000033498835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28866883796192644, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1342409041995394, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.9281173926193413, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3925323482809849, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2895655006242277, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9522557816929731, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.172965261744214, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3072771881032648, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9152594156622506, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9889257804654656, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.17645586337194613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2023585472877991, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.04808163716303526, enabled: true}
  - id: 140
    best_fitness: 3.172380256186531
    last_improved: 88
    created: 88
    members: [10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080]
    representative:
      id: 9988
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.33951138379524104, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3834007381861055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3072563587902084, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.10891145676286904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1912186662528206, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.493026459517442, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.859388450024458, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5739365089041915, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.021811872791278275, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.24209475516168055, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.36790401087740365, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6700494931884524, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4269355016297125, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.6094148699502444, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.024782154806015422, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 7.350990685203005, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6095723457533943, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3931215482177228, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6531074259343053, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5798227348110552, enabled: true}
  - id: 159
    best_fitness: 2.3077951638390872
    last_improved: 99
    created: 98
    members: [10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5217061420792002, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16291507437262498, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3338164921792719, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3372073635333595, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.3272836454427304, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5473305334630421, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1445459077482212, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9227687890047613, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5528059353535362, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.34469651413755664, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8985427058625997, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7297583015848863, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6152731337064163, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7133038979254236, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9532114593090109, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6879084616146719, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1951110134255583, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5404596807785946, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5870129207395953, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4084007381281738, enabled: true}
champion:
  fitness: 10
  generation: 47
  genome:
    id: 4703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9385196140874956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4719575424114473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30943858895843673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0369754927680779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3092296046264063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0977283145286652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8315151647329108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37299104426677027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.917400046875519, enabled: true}
history:
  - [0, 2.037589756901587, 0.05119421683835358, 0.2556028363151961, 0, 34, 4, 6, 20, 0]
  - [1, 4.5375218334604615, 0.15376078868830376, 0.5427896489689966, 0, 173, 6, 6, 20, 0]
  - [2, 4.5375218334604615, 0.1372338064553352, 0.5267288101732273, 0, 213, 3, 6, 20, 0]
  - [3, 4.5375218334604615, 0.1440603880466933, 0.49308393010750895, 0, 300, 5, 6, 20, 0]
  - [4, 4.5375218334604615, 0.28664915203948294, 0.6248871448993494, 0, 417, 6, 6, 20, 0]
  - [5, 6.940993020940462, 0.32375491950484536, 0.963362575856663, 0, 515, 4, 6, 20, 0]
  - [6, 6.940993020940462, 0.385352677402023, 0.8136701114773862, 0, 625, 5, 6, 20, 0]
  - [7, 6.940993020940462, 0.33435301385587257, 0.7808565938701527, 0, 700, 5, 6, 20, 0]
  - [8, 6.940993020940462, 0.3653198104283665, 0.7872522179849438, 0, 800, 7, 6, 20, 0]
  - [9, 6.940993020940462, 0.456842904947814, 0.8381150850309108, 0, 900, 6, 6, 20, 0]
  - [10, 6.223900891501032, 0.5258071112207552, 1.3798186242995871, 0, 1053, 5, 6, 20, 0]
  - [11, 6.223900891501032, 0.44682500938646347, 1.0201862463334257, 0, 1181, 6, 6, 20, 0]
  - [12, 6.223900891501032, 0.5175250103397062, 0.962524791494998, 0, 1200, 4, 6, 20.02, 0.02]
  - [13, 9.178411787072054, 0.6973545281593004, 1.3547262073980169, 0, 1327, 6, 6, 20, 0]
  - [14, 9.178411787072054, 0.7807634667866065, 1.4603023285847472, 0, 1412, 6, 6, 20, 0]
  - [15, 9.178411787072054, 0.6994802773762868, 1.3595287468822357, 0, 1563, 8, 6, 20, 0]
  - [16, 9.178411787072054, 0.6422937527545042, 1.3392131778484193, 0, 1613, 8, 6, 20, 0]
  - [17, 9.178411787072054, 0.6853404947951839, 1.3500737782657113, 0, 1709, 10, 6, 20, 0]
  - [18, 9.178411787072054, 0.7597546969167126, 1.444044932519628, 0, 1821, 7, 6, 20, 0]
  - [19, 9.178411787072054, 0.801039798016345, 1.4036893205079384, 0, 1930, 8, 6, 20, 0]
  - [20, 9.178411787072054, 0.5873489211022017, 1.246908625150494, 0, 2013, 6, 6, 20, 0]
  - [21, 9.178411787072054, 0.7219503542433711, 1.2686299728367878, 0, 2115, 6, 6, 20, 0]
  - [22, 9.178411787072054, 0.5981779974829183, 1.210101144910676, 0, 2200, 5, 6, 20, 0]
  - [23, 9.178411787072054, 0.785336257619837, 1.2184361620909812, 0, 2300, 7, 6, 20, 0]
  - [24, 9.178411787072054, 0.6863579263281718, 1.2462423494890924, 0, 2400, 8, 6, 20, 0]
  - [25, 9.78170207972062, 0.7593515105870925, 1.4063699761160093, 0, 2549, 8, 6, 20, 0]
  - [26, 9.78170207972062, 0.7071380354937683, 1.4919915879756895, 0, 2632, 6, 6, 20, 0]
  - [27, 9.78170207972062, 0.5816295648288379, 1.4147876266119477, 0, 2737, 7, 6, 20, 0]
  - [28, 9.78170207972062, 0.4392520392800833, 1.4227209200254716, 0, 2825, 9, 6, 20, 0]
  - [29, 9.78170207972062, 0.5109572033970534, 1.0786613419898687, 0, 2900, 5, 6, 20.01, 0.01]
  - [30, 9.78170207972062, 0.5018184506318274, 1.357722730132549, 0, 3000, 5, 6, 20, 0]
  - [31, 9.78170207972062, 0.38385574325608185, 1.0333238796634632, 0, 3100, 4, 6, 20, 0]
  - [32, 9.78170207972062, 0.44627968389168765, 1.207204028035858, 0, 3200, 8, 6, 20, 0]
  - [33, 9.78170207972062, 0.48677491495311437, 1.192686391389134, 0, 3300, 9, 6, 20, 0]
  - [34, 9.78170207972062, 0.4299054611622511, 1.1268024566970654, 0, 3400, 10, 6, 20, 0]
  - [35, 9.78170207972062, 0.6378344014121601, 1.4039518762615324, 0, 3500, 11, 6, 20, 0]
  - [36, 9.78170207972062, 0.5377488014275628, 1.1317373082989617, 0, 3600, 10, 6, 20, 0]
  - [37, 9.78170207972062, 0.5595179252007598, 1.1267730584935316, 0, 3700, 9, 6, 20, 0]
  - [38, 9.78170207972062, 0.5514847817011038, 1.157034588339065, 0, 3800, 9, 6, 20, 0]
  - [39, 9.78170207972062, 0.5725290183529117, 1.1970946635033093, 0, 3900, 8, 6, 20, 0]
  - [40, 9.78170207972062, 0.6484494318178288, 1.2115275316243204, 0, 4000, 11, 6, 20, 0]
  - [41, 9.78170207972062, 0.6300759219007489, 1.1814778134831578, 0, 4100, 9, 6, 20, 0]
  - [42, 9.78170207972062, 0.6070083541767624, 1.224713751448127, 0, 4200, 9, 6, 20, 0]
  - [43, 9.78170207972062, 0.7010213033985255, 1.2349540520858386, 0, 4300, 11, 6, 20, 0]
  - [44, 9.78170207972062, 0.6643297312735781, 1.239926444156, 0, 4400, 11, 6, 20, 0]
  - [45, 9.78170207972062, 0.6700277936407832, 1.2651293462530937, 0, 4500, 12, 6, 20, 0]
  - [46, 9.78170207972062, 0.8096081091192242, 1.512548055600791, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 0.7908322863898911, 1.5733076228787763, 0, 4703, 11, 6, 20, 0]
  - [48, 10, 0.6738117812845283, 1.36024196045093, 0, 4875, 12, 6, 20, 0]
  - [49, 10, 0.7014646220795214, 1.3324542445030376, 0, 4900, 10, 6, 20.01, 0.01]
  - [50, 10, 0.7252694049298709, 1.5104833315130488, 0, 5000, 11, 6, 20.04, 0.04]
  - [51, 10, 0.7588699526078887, 1.5676566785422694, 0, 5100, 11, 6, 20.01, 0.02]
  - [52, 10, 0.810218565395907, 1.2927347726017184, 0, 5200, 12, 6, 20.01, 0.02]
  - [53, 10, 0.8209527394502557, 1.3061221386582154, 0, 5300, 12, 6, 20, 0]
  - [54, 10, 0.7610985854584333, 1.236308754626381, 0, 5400, 12, 6, 20, 0]
  - [55, 10, 0.8645738361809377, 1.2252726057533034, 0, 5500, 12, 6, 20.01, 0.01]
  - [56, 3.629765551641921, 0.5232671884509803, 0.7188684812523577, 0, 5649, 12, 6, 20, 0]
  - [57, 7.181186238397595, 0.8450016242797335, 1.053003141102022, 0, 5744, 11, 6, 20, 0]
  - [58, 10, 0.9183613836913389, 1.5078861043879348, 0, 5807, 13, 6, 20, 0]
  - [59, 10, 0.8912108611707029, 1.4642582227930856, 0, 5900, 15, 6, 20, 0]
  - [60, 10, 0.8693637115323386, 1.366085676908504, 0, 6000, 13, 6, 20, 0]
  - [61, 10, 0.947810404436876, 1.422320029713421, 0, 6100, 15, 6, 20, 0]
  - [62, 10, 0.8236141555650894, 1.3399161857626887, 0, 6200, 12, 6, 20, 0]
  - [63, 10, 0.9410962709488814, 1.582720713946494, 0, 6300, 12, 6, 20, 0]
  - [64, 10, 0.8622079813296146, 1.3830481893781317, 0, 6400, 13, 6, 20, 0]
  - [65, 10, 0.9018600376352119, 1.559750954363667, 0, 6500, 15, 6, 20, 0]
  - [66, 10, 0.9563472414835903, 1.7220516818125822, 0, 6600, 14, 6, 20, 0]
  - [67, 10, 0.9078651664189278, 1.7343154120622026, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 0.7723599799145007, 1.5543467632846957, 0, 6800, 12, 6, 20.01, 0.01]
  - [69, 10, 0.9654922156017781, 1.6620714053098968, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 0.7628611983646367, 1.5910070758253594, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.0459130475330027, 1.8759426674536135, 0, 7100, 11, 6, 20, 0]
  - [72, 10, 0.8867839028303186, 1.6837329493803128, 0, 7200, 12, 6, 20, 0]
  - [73, 10, 0.881999858101509, 1.6684525468349276, 0, 7300, 12, 6, 20, 0]
  - [74, 10, 0.7706218316694711, 1.6231938615428168, 0, 7400, 12, 6, 20, 0]
  - [75, 10, 0.9097399414832503, 1.6313486230367464, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 0.7206517616792076, 1.5919456204111073, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 0.9284768281486545, 1.7988506713379395, 0, 7700, 11, 6, 20, 0]
  - [78, 10, 0.8203907905629141, 1.6058386224485908, 0, 7800, 11, 6, 20, 0]
  - [79, 10, 0.8694151522899797, 1.6624670471252723, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 0.7757564438422172, 1.6105810835264023, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 0.8712331913085691, 1.9072143177494827, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 0.8117437306715375, 1.840990798379763, 0, 8200, 9, 6, 20.01, 0.01]
  - [83, 10, 0.965923534942056, 1.438490525199036, 0, 8300, 8, 6, 20.01, 0.01]
  - [84, 10, 0.9168934192577738, 1.3649738610677862, 0, 8400, 9, 6, 20.01, 0.04]
  - [85, 10, 0.7667066725308728, 1.2850836171383175, 0, 8500, 12, 6, 20.01, 0.01]
  - [86, 10, 0.8531144235669398, 1.4737406159732171, 0, 8600, 11, 6, 20, 0]
  - [87, 10, 0.8880275424787899, 1.5072013522302972, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 0.8505966056189388, 1.4901362083407828, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 1.0269044933549523, 1.628031042378728, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 0.9210789132440226, 1.4249014189367268, 0, 9000, 13, 6, 20, 0]
  - [91, 10, 0.8870532022320063, 1.4404747080779403, 0, 9100, 10, 6, 20, 0]
  - [92, 10, 0.8724427818098401, 1.6997554001975956, 0, 9200, 10, 6, 20, 0]
  - [93, 10, 0.8409526551881765, 1.4632486268507545, 0, 9300, 11, 6, 20, 0]
  - [94, 10, 0.8181572729378405, 1.3995140781167825, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 0.9859320847556574, 1.436235126947878, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 0.8513113315033004, 1.67780176794107, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 0.7416006395235668, 1.3970752950737624, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 0.8226344201133502, 1.428194662642841, 0, 9800, 10, 6, 20, 0]
  - [99, 10, 0.9278264400763108, 1.6656682997397185, 0, 9900, 11, 6, 20, 0]
# checksum 52d6868e37ba8322
