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

rng: 4576888991286022958 1662103387010069153 16359557003821392642 6071583898071119463 16509580537868279221 8494682537981208080 15691890301793875992 11881376500267606599 4627475598935895398 508528809922072840 11086473405253041282 2534007112333119298 6566849719699223963 15247388509975969880 15596760368297823471 16975609791887018719 15849502791246058950 12507189262362232084 17521567017553718190 146921508322814733 17489641251236926323 6289905272541827093 11863404971720424649 651285353335693589 4854584630806229154 18245997308650634553 14693768510946558550 14697619010871950687 9474428229342444408 5792455326666287980 17685604652816650485 320580254469519675 16298310790940076559 3479813618228084309 6648127938861900207 11860269376246679730 9404836600472462762 9850262280748229987 9840238809323622879 13142731949100108855 8314862473408015723 14869572121511173728 17807847763263370560 15632113966177159441 5045014252026253077 7149286705562600659 4968221697465372987 15792400521510236867 1676276806989664637 1264930176081408735 9017335093676694835 1550168479507857956 5745314212958543589 2960434291909138798 10678627311322178294 15256784358575108274 14136117171581522634 5526343704009505608 6290668708587181427 18149892820563013826 4339406920217006474 9589682726998218076 2410938966069773087 14315886172612205291 16752716497164687833 13611412808252789521 4971826751341708868 16942049469347696196 430992100527692930 3246621720539540112 2220166263328287418 16603347912444364582 5666989691138869615 15735759110835989358 3040969373620097260 2147508300276799826 9452982587813016400 14547501948745955215 3337458234519219768 6667028260548493201 16101194624781212374 4031187428870026667 8100163254082400155 6048715158954530119 13748280884052884479 10244130660183293746 2535488046219824854 11966226410660622683 6187829133216717237 8806768935607492563 1628440857241165483 13913763667695389598 8751287602118010940 9060297808993144067 13286754763774809059 16582328796327365419 12015808968571905123 3048837703917760637 12615875914044057557 9126217099426646046 13015930268121210617 14559345209799614532 643394367848010952 18176353233395731294 5801037673009204967 14798012415768964916 16989620488189006686 15452968576084545599 2781578531236454918 8666588468199649397 8777212354356514258 9704394943371310385 13329443719164390963 557098540914885546 11573565460834808980 5451803469326531331 1383668256805726738 5767853885466779897 14823400759671530714 3609861232345487617 16628584431621586681 1786410109740338237 1039631521419947558 2818387947022918308 3074238113297507122 12959465503133365635 6501998841402210807 6132937366564678769 14282378215950426403 8751736960190040939 1621604721189417736 472067929175603401 3074014916959438566 549095697677306118 10527907805535674388 426239726278204420 12306699664835200565 8807310363014772790 17670855917579034679 14186396492269320862 13695024362337615798 11806441226783782774 9604636943268641234 18044870077371617929 9855668445121350984 898372840712335924 15368860131652551512 16358587874249167986 6460694457080053876 7913430635995939251 9197091966388595872 13437851937756642768 4441475318695428768 6859446531668312329 5098157875021082564 7393390978432999784 5466759210394956140 5121341002536478120 5239702719822490597 15626687283106398035 13263625186589254615 455076152516283507 5342454044172875533 15671248890840231507 10829262236814415959 3149784113718793875 5166079365247907520 14260271053885009354 5479967206236336047 14542519092215305194 6914840733223365227 7779090235610350366 13582957714900002987 2885129718290476626 11342551841123544122 14601277650058142026 9720519732051539187 10868665117839708371 9943388619716157655 8359305506987260881 596996070849339729 3972572369348884254 1881738551642554242 1023319253784716032 14255065005522386824 9114021412113184340 13956733905962921170 14614724349309863089 18284987633454862034 10408628627541977829 18182077350818336549 8105478286860032740 11057506330528886656 657935538572614710 15940949797384108896 9665799538029658796 8621059617383221600 653653347863493942 8597254179225567788 12111310531306433195 13479443770591845267 16194381929053369867 7312698620851734578 368804629089887294 4469593951211942964 13544841858219326418 13793862323793599024 11058803699721351043 12643759823815911150 3637746506279030642 13323642147521511430 15719680308464669249 14231654496886846414 8416496367401070181 2294213387805407160 1468386878206152655 1171090521933894956 14019102538934805692 7575771681588201307 2880033687093281044 12734399787734459910 14829509268695857129 200264402126361027 13641704125776691957 8779696215830972384 9207420616203201196 15923986321345109995 1323806642718659090 10795382480228751556 4924422640681887113 3145237712037589413 8998684084192808112 4234526055328337920 5368996822376826513 13107373392222379196 5478157704128600965 1017377153473444015 8450634438525422654 692704315624273099 3461971236828768441 15621500224280776387 3902764156384896208 13490752820584097869 4955547551808531422 13434471958265037961 10930820660179482376 2471930126485454043 13185941965958975569 7498456491342229429 13513412207285627781 11840940947033410671 1682200108340605588 12223696037763001016 5789580942026067634 9384971394727005773 14858643940076151224 3423906105037320331 13035200996295213994 12367287765285004959 12237705032081446171 11540859803072137048 1115128973705158225 15752397910231358039 17676302552257182705 3041854027034499198 3451323572988616929 10989354066207097670 17325829116093929089 4378306074677394975 11268437789343835729 8260290559632471921 7451005933003413043 15913870765576652984 909964791594136985 2755147248613813147 9009168180938575423 3608590018557358011 16391151411827893089 13100713153402302088 4056222078289969812 4441707682420207031 8634357690960905526 10602555672447892218 675867775787070245 15858267743565340633 17782626288155351494 18185958334740332124 2616371313114422526 11535180916446126506 9373474895812192322 16001848360607359296 4042384096840260529 15330270787998588236 16631155309748511728 6060063777405851123 6387759786113113127 17706625537000700428 8974700597458638022 16320304742764751105 2787186684061279881 17546271622272019470 4750749176040665472 1469568375803975648 2677290342604069282 17217763831034007260 17654082622707972306 14111266507810637867 17885196842094338599 10042335612895008419 9095718262427841968 7595358021082382742 7907741563867646207 211
next_genome_id: 10100
next_species_id: 139
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 8, 25], [12, 6, 27]]
  splits: [[2, 6, 12], [2, 8, 11], [4, 5, 9], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6746546014301962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.185739875965697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803943422303263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7692877532260978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6210074637132903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.884239521317806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3932176792576505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8991060448846522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5443025435313649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6825181618222507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3250173564154474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2099552902258597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.308536810332303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.18498255235859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04595175464899334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41296817125069785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5328153518205785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0235602156628845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.307196261497773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.273062714418417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.100527563172921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.037076314701196655, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8990764317827272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8364012135073139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6746546014301962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.185739875965697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31816336451842875, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24427854156914158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3099583264189871, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7692877532260978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6210074637132903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1334569357080624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6746546014301962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9604562829900167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.605570998586158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8451012598856197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8634760589627775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4465668999326142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6210074637132903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05357164901654987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.313045782241534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8991060448846522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1948305988474398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.682276249920932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3250173564154474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2099552902258597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8324027874452726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.18498255235859, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7191822055887327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5032998066662182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5328153518205785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.543254004200985, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.307196261497773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.273062714418417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.100527563172921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10032081797566508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9104169857642197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8944038773970517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7359170024098091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.695453810224186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2659227017509542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8073834800869533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5149857195400285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.528704364815038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05367987537965873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.01906132481045597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009128943435058101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.567603222134138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30033402572319373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4846929554333679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.313045782241534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16781680010289013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.682276249920932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7800957828734908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.313358607698568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5328153518205785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2804062577018296, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.496776152025237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.307196261497773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.273062714418417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8775131074917504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8017020219031123, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8944038773970517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.695453810224186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2659227017509542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8073834800869533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5301938881748569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.528704364815038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9436797986328211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04165889606743419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803943422303263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3135219032196153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1080451760951084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.567603222134138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7979019620418664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8323417533879316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9841406252726064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6573918212835492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15619051434716336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803943422303263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6654548286956745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.906540574363569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.034900873689301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9006159746628234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4506519025971136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9516904737318823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7882022124468997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7800957828734908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5345854538139556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803943422303263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.668491771384381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.034900873689301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5533853110662653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2090995797520003, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4506519025971136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8010244004199278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28120550720033594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.798760374535711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6573918212835492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36189923504157984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7803943422303263, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.616218687482761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1272163271606808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5533853110662653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05357164901654987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.791815961239252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.912720661004367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5443025435313649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.882536674967727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3250173564154474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2099552902258597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.308536810332303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0872979040736923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15733789873908832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41296817125069785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04001280475753988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0235602156628845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5204277697342303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.273062714418417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.100527563172921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11050133725909553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7557089609329758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4506519025971136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.682276249920932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3250173564154474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2099552902258597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.308536810332303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6573918212835492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15733789873908832, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306557273740042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1484031689904849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2016902188125986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.668491771384381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.831901627190299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.100527563172921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4037214241895572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0064006754968302, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6387983047963373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2972321440463794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5158699072653548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0078720247312722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.695453810224186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2659227017509542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8800525110854567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5149857195400285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.528704364815038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7360294151616431, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.71757714227685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3873751056963757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.567603222134138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0927642088812848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8944038773970517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0695197489211212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5479571135916298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7800957828734908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5149857195400285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.528704364815038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05367987537965873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36488114064295596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.845887903321739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.280808682360445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1380265993968246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3894810060260964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015488080679364899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.158160133588534, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32460646797650816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8135548987296004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.602381268098592, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7272297477632537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4000983681653896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6924150337073878, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2167593916766626, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2452359939660045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2936170197528328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8284147615943317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3717594949960876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3611434516780637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8970723532150667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1275213883150923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8561205515178212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7204682075219555, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19302947725706487, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14623688342229912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7820171583340452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1749746197949111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1860871103314454, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015488080679364899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.195449066222197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5134919953684967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4425910764360347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.561461823420621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.52539289206179, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00699972377831104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25630208189868925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.526204619908738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.68131830865153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19652639704650499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8970723532150667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06410592796363146, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6178341228638287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2294449754580425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.132232170633827, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.52539289206179, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34836771277374723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5753432886407073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.158160133588534, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19391480563873326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4685234905530542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.954556021470403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0256355608437987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16165154549595734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.52539289206179, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8406291181530023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19652639704650499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8970723532150667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1738832517040034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7204682075219555, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09881628473948764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1853777639954703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015488080679364899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47110077906893877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1677961543957438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9338048380437761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.158160133588534, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.020312459871465793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2936170197528328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2132519106891141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3717594949960876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188658317202934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5598184432046237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8227793314111086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3233914476779738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05885046050063141, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0190080855479011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087651758274408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8891296809645315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7204682075219555, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2936170197528328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6590075058312729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3717594949960876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8970723532150667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1738832517040034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087651758274408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7204682075219555, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24024694476956054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1058433500102528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19391480563873326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5579858118735208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.015032448951546984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19652639704650499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11037113619833006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.025672125198938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.52539289206179, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4100105731972869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2881531014575697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7657945149246999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6438962821373626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8202549040514123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1418228443976612, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1738832517040034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2254569390297907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7602944145525817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087651758274408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8533008378600396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.52539289206179, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11684435057021886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13906075643893767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37337149665096037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.746791429538509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.158160133588534, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41532688545749674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6590075058312729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3717594949960876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8970723532150667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04156813913451143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1738832517040034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5852906529637052, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087651758274408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7581832307400359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9969151276205588, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7204682075219555, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20991999915085935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015488080679364899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6590075058312729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3717594949960876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06075325533068286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0960009442798169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297061721172954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8696564680853583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.424893439114941, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.134184635522863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3692904816129736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8175701410035578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3138229967921142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5021298357341933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3519836534781201, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7390370202298804, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7655556039008564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.012907241426584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06823450942678944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5868232251442413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07892155147192323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22923044291100397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2821588382969822, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.51092119227801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.33233821364897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.795402092508334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1434650557003616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23882783066654661, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4145957644628479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7869467460489891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09002964103054567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2295878502149393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.815884137400365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.538753859026408, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17944607326209577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4671101178324286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5962624708712723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6866762826501009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36627124582718196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38272164146540455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4916251071515594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9934241761809263, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.045750218456285616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2020710910083414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7869467460489891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2093302640420396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4414694747907051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.714223482917158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7651453057855456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7082228166890565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7050107294670332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.030236959104836814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8039141938737894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9122735183201363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06823450942678944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9346494128404756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47848266268687567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4549280453209033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.309609464397918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10291268953425331, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6635308355471872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7061398290719775, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5290291563132589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3717824194174791, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0163550447285206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2450111613526715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.3160872437601645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1313923559336911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9122735183201363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4135312214857738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2529533843156479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47848266268687567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7042639494155807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08546193399976965, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.467055150005228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2102242990743395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9188274205732754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.265962005306422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5021298357341933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22174958602458428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2567993938495619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5829995716142291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49669202927843015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2083722100827725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.467055150005228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06823450942678944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7279755019878026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.265962005306422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.145302388307382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.045750218456285616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8219872296065591, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0729479155777955, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09802610523061173, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7292621336086831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3608748576930705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.133638420613844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0955635841637803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16279486632000517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8856112513988506, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.8406099034817665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6898626679552743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.012715728980550955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39082672415633246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9634301761893862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05475876263065271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4919239637628291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0672132040627829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4312577875500502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.371604732301009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.12917572041825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.434404645758545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2540835830477842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7326326834491026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7292435109242594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13387131944633213, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3063388731606935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0914849772696422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7416147004629035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0723483143140133, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4090963458841246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17265690407676026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6300194888176944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9611429426147449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5953936662354335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5532151934936956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6074415223183001, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4329242798643691, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8900514809252913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16802360178387674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6288391177693695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6238316358479576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1753352512599116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3479352386678607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07892155147192323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16448419523514923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47848266268687567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10778293797822025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06823450942678944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3639657081080143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0876170802266278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3940934046467306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.919574891835853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29667602332342335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.036114467857231755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47848266268687567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1615955825925089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4177776211480992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2103064138620092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06823450942678944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7698221254675786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7003657490871151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8829832388864145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08223133164396748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12060537721790669, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.012299885061443971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47848266268687567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4050437326858807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.319203930544699, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7793357779539485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9571681570099901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2102242990743395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46585624311388185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33043901441209894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1397969468148341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1414116230506948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21787621520021205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34936799554100084, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2102242990743395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3131518240973571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1500719281599816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1020316489182458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7797732230419079, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.991302170865374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5021298357341933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0094453443955267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.00683113171325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7231194824176365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09208249528095946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1285757830118912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.265962005306422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5021298357341933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6594974474187327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3288025893062585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.013917071806427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.045750218456285616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05102124996007099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8239454703439669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8124122010442343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0532552427488113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4751223903068136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2102242990743395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02545358998775138, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2317800283254885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725254282035428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4718321693795049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0316447738585306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.265962005306422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5021298357341933, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6128309997374666, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7740508228446519, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.045750218456285616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005884643457098715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28447107038363667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.794396495403257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05765074130351466, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6200850612156676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.633221717380323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8226565939039299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2999956254971805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7018245667259879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1375962352513994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.132947483670475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.046100249445976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41009051829891185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2158298418436355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.896860701151402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3735026947672537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.019552762363112597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.429873267990145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7428984977053744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18738527048821718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6376315053877177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3991347507089529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6180915781166862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0509065061694507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.92135429748917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6200965511723704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1073512785992361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23240925379652788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8034168150612981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.485065169529416, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3361321614670474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.239534908519693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44894298990704157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20188205416497257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8582064741780675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.213461038196834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.665860859743307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1578995837091748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.760462548620677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3250912586123608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5258198245919755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2234709213236785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8586995154508734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.474328164871308, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3991347507089529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0286748250970175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7094736134260724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.515991518582277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5691590492704717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5322498524716397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1043513277471373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1073512785992361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39876611990120825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6425170499310091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.219666621247862, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5609961279235853, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8197277951305082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03446651713709792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2159778991494306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33127405475073046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.92135429748917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1073512785992361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7086552332494569, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5966398536908417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.899520929966576, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5609961279235853, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9887525175275846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2539258830169027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7491288482204297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.077474262140453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.428097925786802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.650935470819483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6725046747926651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4767630218788184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6207191127901968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7094098100280438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1372798735759773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9241928035952955, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5900893054682497, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3656928251443455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28843772357632846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44894298990704157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44809933317029205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6310387939306175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4303734480087974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05023074034464803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4267089763804983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2369132760567623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2731627016983402, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6739267670869802, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.27324850232115, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32581752403961994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.645330924328576, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7865731841073569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.665860859743307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9122095928572047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4303734480087974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6340908144775457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.768217268724998, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.563002216117539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.989328710773767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27472965000724947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4798285918854148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8585047657421048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027628399542664495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.760462548620677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0179622127323313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5669548972223235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2369132760567623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8586995154508734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.048594977679963, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6823431278027363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2368425641309594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.173796562718973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33271162000753673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6064348917701676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5206057189615727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9165204085290056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6567821765806316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7924943337156254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5638486106739093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0329836083920996, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16309476625604608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4711472314042073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5958064599904984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9185330123550057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.467591142930613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24340565206271816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.411594242246469, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3991347507089529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2551135931832171, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16305773948532232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33127405475073046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9991208976554364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7320319534868798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1354983033023034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3299911518763712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6878041509448777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6425170499310091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.259290049267808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6616779992796873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.003686628649809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24390940117225818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.572316842605403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5206057189615727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6567821765806316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7259060349605164, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7109031808390314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.25401364829422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9747205737971147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.37784241188542106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.156008985661554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.782096786513068, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.467591142930613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07074285650380063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5116526266390173, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8197277951305082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9327817416351195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33127405475073046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5668616947823555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.466967789121055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.077126605328535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5088417422731251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12480343797233079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5966398536908417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.273982880419303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8597279081054665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.761364321881443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2135106584091067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6064348917701676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5206057189615727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9991208976554364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.820751118681663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7262590683520421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04098855826996306, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13806954036755892, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9185330123550057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24340565206271816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7527696457748476, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8197277951305082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.239534908519693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48832581773022476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0839452521106367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7241195673325634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3526459933288979, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.334700531028719, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3391431831974248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07079142702154306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1388187978309405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9647261987606877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38110963392539743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2005657843700592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6310387939306175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5882741515729716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05023074034464803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.463412801439028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.543514109626916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.653598920721872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2731627016983402, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9709930891502458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24295282658650796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.024142235166197568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5900893054682497, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8197277951305082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.239534908519693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33127405475073046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15050746952419058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.252068036989427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0839452521106367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7109031808390314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12480343797233079, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5966398536908417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7674144068182476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5552847080796937, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1388187978309405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6180915781166862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6838353975692915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4798285918854148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.665860859743307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5127192071982998, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5481323645981826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3483295682149728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05079160451845949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5625103800065887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3309114053271274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5900893054682497, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6406787544239982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43682734387665856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20436435070465642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5904781845398052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19566029891536213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2610921789277705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4532825005435075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25171129863650027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4965713695192697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6515230438365331, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02546537271212579, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.467591142930613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6554917435367007, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.563002216117539, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0387990365641313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44894298990704157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4798285918854148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.665860859743307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027628399542664495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.760462548620677, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08810417464345166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2369132760567623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8586995154508734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.474328164871308, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1388187978309405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30874548267003954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2851225977018715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.077474262140453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.311174487030815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4303734480087974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1608201010020598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6703859812897436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.474328164871308, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1048373273207575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40433322629427404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2539258830169027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.077474262140453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1120984448620623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22049355098719156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.311174487030815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7701988638614138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5828605445535415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6207191127901968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1372798735759773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5900893054682497, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1388187978309405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0454984477902034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40433322629427404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7094736134260724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.077474262140453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.246350766953252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.953724191587622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1073512785992361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.331040839083548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6425170499310091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0110860612905883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6703859812897436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5609961279235853, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8197277951305082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6180915781166862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6904321951970813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8699809073726166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0514811954848224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6103441279906885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7109031808390314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6207191127901968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5625103800065887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4905549564371539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3991347507089529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5763308368513491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7094736134260724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11174183051797226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4798285918854148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9661694703603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3556133316498187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1073512785992361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08643368073252874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2369132760567623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8586995154508734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8438483400249106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.474328164871308, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4149906248869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4717437736634096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2581180551509186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.402448395119528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5291301129072196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2573652836707412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0464472181402136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0517896368752513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15913353372165628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2064997805670203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5578136055889624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0623161267483923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.954458281552194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.474498827030877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9006992928878973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29092654154150194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.832862440535554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7785904063855376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47050018420154716, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3572209987837036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9065439824337873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0464472181402136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5894644439601946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6548769530424902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7941874264108477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19529300039718558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3572209987837036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.420025946632851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.474498827030877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5894644439601946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3890691145191874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6339190023094625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3395559822479639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1188153044644453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.541046720057689, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.546901018439532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.450424589728949, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13669045980127498, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46153591685648276, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.483448653918987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2573652836707412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885145648493296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0517896368752513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1378524874839233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.024098635578914118, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.62743161874224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.258572054247811, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24563159075518382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14688187816474463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0517896368752513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09865325830272077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5894644439601946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05298715101519269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33317735260639075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30517452473213447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2762862673774644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.428469037961581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8667458390157292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6645533893162197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2573652836707412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9523000178313628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40064134852700084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3180607743295677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1703729352835186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7159225781504301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1378524874839233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.242323931932316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.817700281322281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5731318041552879, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2573652836707412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6740728483663798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06571686299553514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34419964590874935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1378524874839233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3061624525206109, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0623161267483923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2490614349518508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6341229840139984, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.967860972101976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5296053516858957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8072691664815368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0464472181402136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0517896368752513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6464578738212405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4555624425078886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9693571889983845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.153094497737882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3572209987837036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2573652836707412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0108077122724872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008484627983491783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5894644439601946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.792389282599792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6397205560077985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14458783904039238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4944943706647724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.751136794112581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0623161267483923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.796800530811666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22504965159333468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4717437736634096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2581180551509186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.343532066755568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25127855073957384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0704875896686636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.52419729344187, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30478931282624927, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.420025946632851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7135536362217565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6848888078977775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9006992928878973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3312880978096864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5682462924463103, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15016131534513333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19955132221230096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.017064324713975676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3572209987837036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.420025946632851, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7503069480073026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12776844029258072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4434026107050468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9006992928878973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3395559822479639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6397205560077985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5234310409333247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.055364220656127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.428469037961581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4149906248869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4717437736634096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2581180551509186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36806143859906115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4216091300546052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9693054821781453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.723268925033614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.768241929356229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3191018205072148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7120435143285146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3395559822479639, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7011964387811018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1937486861489908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4149906248869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9026734713380726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7540337296604698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.541101261046917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0517896368752513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.274014871059704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46573567750289613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9211805325639917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48667080597856827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1378524874839233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14714174176541206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0623161267483923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6059538319834143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5164544453325477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4291211801023268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21656765429119396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9270750317842524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0623161267483923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2786324202546974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
species:
  - id: 70
    best_fitness: 21.169258999318217
    last_improved: 92
    created: 53
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8052175487205706, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.950712770039626, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3139090299014387, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7540205782663865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.949528380112268, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5638800396282726, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5646566442110577, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6746546014301962, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9204211447804088, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.185739875965697, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2481679898796455, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1100808137322476, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.971361010393826, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4934101598661448, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7314528722110099, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.7692877532260978, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3015713255805694, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6210074637132903, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.051806696174351186, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.688446782299547, enabled: true}
  - id: 90
    best_fitness: 18.787014252405875
    last_improved: 97
    created: 72
    members: [10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.282515121594102, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3089989966433432, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.24478525039498278, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.015488080679364899, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6160613675880702, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.6110248111987002, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9292995511224051, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8895246226951128, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.08897428389610268, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6799895457440879, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.00847624974867342, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09155045037078735, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9851025987984605, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7638717503676162, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.553390471988969, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7002652190869113, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.789003722942113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9622928634967789, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.11595610080603924, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.158160133588534, enabled: true}
  - id: 97
    best_fitness: 16.163148620269506
    last_improved: 89
    created: 74
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9932
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0219120065753369, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.4707044280842365, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9980758560895318, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.10058969463288156, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.72890457113518, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20591792067735182, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7056344093159301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.9657484402534227, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3491926961583043, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.19238257952035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8399204476872574, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7076018112638127, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.07892155147192323, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.20916775260153872, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05115377517654074, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02079423205526082, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.41273022055760367, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5382957040901584, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.69054267601162, enabled: true}
  - id: 105
    best_fitness: 14.571865809878108
    last_improved: 97
    created: 79
    members: [10058, 10060, 10061, 10062, 10063, 10064, 10067, 10070, 10071, 10072, 10074, 10077, 10078, 10079, 10080]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.1388187978309405, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.221807584255178, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5269184849408757, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6180915781166862, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.1140653288954647, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9878998787245805, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.077474262140453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.9607422020132397, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4656971478023877, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4303734480087974, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2642735209848864, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2814935911158087, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3531752224516929, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.10816301525582714, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.40516918124932955, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.361519019670152, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.5900893054682497, enabled: true}
  - id: 124
    best_fitness: 21.169258999318217
    last_improved: 95
    created: 92
    members: [10082, 10083, 10084, 10085, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.771464168767217, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2761975967293537, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0464472181402136, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8032264847760253, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6378210861507266, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6988921043920875, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19080134219939657, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7135766382278359, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8007111873147374, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.6629059338323597, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.463355804440428, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.31698884557065476, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9814031390070718, enabled: true}
  - id: 135
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10059, 10066, 10068, 10069, 10073, 10076]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4274531937823036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2368425641309594, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.33127405475073046, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6968019684122124, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.665860859743307, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6403795259045093, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9765746793983987, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5847715901511097, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.932474548189449, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.25401364829422, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.4254436456223027, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.34359632170729254, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5177261054922305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.9757031159236, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.467591142930613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.707322167353991, enabled: true}
  - id: 136
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10065, 10081]
    representative:
      id: 10065
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.563002216117539, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2300031571437391, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.989328710773767, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27472965000724947, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.05580740382775151, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8216374828167268, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4798285918854148, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.8585047657421048, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.027628399542664495, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.760462548620677, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0179622127323313, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5669548972223235, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.431063572659, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2369132760567623, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8586995154508734, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.38506550910167103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4737385842671846, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.048594977679963, enabled: true}
  - id: 137
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10075]
    representative:
      id: 10075
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.6406787544239982, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.43682734387665856, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.93956383627384, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.20436435070465642, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5904781845398052, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.116430389053474, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.19566029891536213, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2610921789277705, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.65085954585109, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4532825005435075, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.25171129863650027, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2569534791607795, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4965713695192697, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6515230438365331, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3185635605954012, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.02546537271212579, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.278359005196301, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.467591142930613, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4758416531469911, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.6554917435367007, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10086]
    representative:
      id: 10086
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.196426564878524, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3572209987837036, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.420025946632851, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.474498827030877, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.921209672214316, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5894644439601946, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3890691145191874, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6339190023094625, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3395559822479639, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1188153044644453, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.541046720057689, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.546901018439532, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.36139725928252, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -4.450424589728949, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13669045980127498, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.46153591685648276, enabled: true}
champion:
  fitness: 21.169258999318217
  generation: 92
  genome:
    id: 9201
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4149906248869115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4717437736634096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2581180551509186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
history:
  - [0, 10.628533019485607, 0.16697538195198441, 1.1343650061942807, 0, 77, 4, 6, 20, 0]
  - [1, 10.628533019485607, 0.16232867597187767, 1.095316181901024, 0, 100, 6, 6, 20, 0]
  - [2, 10.628533019485607, 0.34075323609548513, 1.6387671593948718, 0, 200, 7, 6, 20, 0]
  - [3, 10.628533019485607, 0.6697655114036448, 1.8875052486164092, 0, 300, 7, 6, 20, 0]
  - [4, 10.628533019485607, 0.5271503400284396, 1.7578050811107842, 0, 400, 5, 6, 20, 0]
  - [5, 10.628533019485607, 0.3709971767496471, 1.3382402349373572, 0, 500, 6, 6, 20, 0]
  - [6, 10.628533019485607, 0.3778434226314576, 1.3205495280525965, 0, 600, 7, 6, 20, 0]
  - [7, 10.628533019485607, 0.5880293539878173, 1.4462199474936468, 0, 700, 5, 6, 20, 0]
  - [8, 10.628533019485607, 0.7322616862729753, 1.5620080748363891, 0, 800, 4, 6, 20, 0]
  - [9, 10.628533019485607, 0.9588551929740332, 2.014434699471775, 0, 900, 5, 6, 20, 0]
  - [10, 10.628533019485607, 1.0397122503404528, 2.3239536084819057, 0, 1000, 6, 6, 20, 0]
  - [11, 10.628533019485607, 1.0234271714689627, 2.1491964585827583, 0, 1100, 8, 6, 20.01, 0.01]
  - [12, 10.628533019485607, 1.4230123616454033, 2.3131390486277295, 0, 1200, 12, 6, 20, 0]
  - [13, 11.31515860820971, 1.308129764305396, 2.5421055617411663, 0, 1336, 6, 6, 20, 0]
  - [14, 11.31515860820971, 1.4242367288167663, 2.5053195393514014, 0, 1473, 7, 6, 20, 0]
  - [15, 11.31515860820971, 1.4682689946293663, 2.7198060635210584, 0, 1537, 7, 6, 20, 0]
  - [16, 11.31515860820971, 1.501691526751023, 2.6788710354454754, 0, 1600, 7, 6, 20, 0]
  - [17, 11.31515860820971, 1.8414243741893024, 3.1625406787754393, 0, 1748, 6, 6, 20.01, 0.01]
  - [18, 11.31515860820971, 1.9264617670561999, 2.9272045639627624, 0, 1856, 7, 6, 20, 0.01]
  - [19, 11.31515860820971, 1.9025223238316673, 3.0703781646072508, 0, 1951, 6, 6, 20, 0]
  - [20, 15.991177828843337, 1.660849192356122, 3.174899413669805, 0, 2054, 6, 6, 20, 0]
  - [21, 15.991177828843337, 2.0494017041751356, 3.6053322965311514, 0, 2132, 6, 6, 20, 0]
  - [22, 15.991177828843337, 2.039628265882822, 3.5216298255682705, 0, 2239, 6, 6, 20, 0]
  - [23, 15.991177828843337, 2.2440386036721582, 3.7530698798827853, 0, 2334, 7, 6, 20, 0]
  - [24, 15.991177828843337, 2.050992076387872, 3.6398365615315744, 0, 2432, 6, 6, 20, 0]
  - [25, 15.991177828843337, 1.91474584674462, 3.4591564300368463, 0, 2536, 9, 6, 20, 0]
  - [26, 15.991177828843337, 2.151787862628663, 3.825309028083494, 0, 2628, 8, 6, 20, 0]
  - [27, 15.991177828843337, 1.5779777801079435, 3.3356512243494914, 0, 2730, 7, 6, 20, 0]
  - [28, 15.991177828843337, 2.2511672718406763, 3.9137098654737676, 0, 2835, 7, 6, 20, 0]
  - [29, 18.034932348150274, 2.5095899290250894, 3.853948264818295, 0, 2961, 6, 6, 20, 0]
  - [30, 18.034932348150274, 2.5416429423152547, 3.9123824417711455, 0, 3032, 6, 6, 20, 0]
  - [31, 18.034932348150274, 2.318408388265562, 3.8108106979495298, 0, 3128, 5, 6, 20, 0]
  - [32, 18.034932348150274, 2.648231109005482, 4.2272715897858655, 0, 3254, 5, 6, 20, 0]
  - [33, 18.034932348150274, 2.162650416796983, 4.350163912967504, 0, 3341, 6, 6, 20, 0]
  - [34, 18.034932348150274, 2.431942443955221, 4.455853967773545, 0, 3439, 7, 6, 20, 0]
  - [35, 18.034932348150274, 2.8444238196149723, 4.330071415648647, 0, 3543, 7, 6, 20, 0]
  - [36, 18.034932348150274, 2.304046228956499, 4.0178091468323585, 0, 3639, 9, 6, 20, 0]
  - [37, 18.034932348150274, 2.210968093963785, 4.155374960837449, 0, 3723, 7, 6, 20, 0]
  - [38, 18.972552962351394, 2.568194868545435, 4.592009859139572, 0, 3836, 6, 6, 20, 0]
  - [39, 18.972552962351394, 2.289438836911478, 3.8738748977023034, 0, 3923, 7, 6, 20, 0]
  - [40, 18.972552962351394, 2.131065907944406, 3.630110351387601, 0, 4032, 6, 6, 20, 0]
  - [41, 18.972552962351394, 2.067462574179203, 3.4968079545728203, 0, 4127, 7, 6, 20, 0]
  - [42, 18.972552962351394, 1.7566104398825515, 3.4051339925116095, 0, 4238, 8, 6, 20, 0]
  - [43, 18.972552962351394, 2.1764905650029194, 3.7309173895550756, 0, 4334, 9, 6, 20, 0]
  - [44, 18.972552962351394, 1.8602876636304555, 3.6078628768938064, 0, 4440, 6, 6, 20, 0]
  - [45, 18.972552962351394, 2.078910592912331, 4.095901278299009, 0, 4539, 9, 6, 20, 0]
  - [46, 18.972552962351394, 2.150054437631457, 3.8556489539158134, 0, 4620, 8, 6, 20, 0]
  - [47, 18.972552962351394, 2.8281973084142242, 4.0849187848982, 0, 4728, 7, 6, 20, 0]
  - [48, 18.972552962351394, 2.0665007490634055, 3.87157574841942, 0, 4822, 6, 6, 20, 0]
  - [49, 18.972552962351394, 2.3165548510231764, 3.701397941847139, 0, 4916, 6, 6, 20, 0]
  - [50, 18.972552962351394, 2.542665218158543, 3.911201393400723, 0, 5016, 7, 6, 20, 0]
  - [51, 18.972552962351394, 2.595264007361938, 4.085886739538811, 0, 5120, 5, 6, 20, 0]
  - [52, 19.289274033898366, 2.8008947097057755, 4.404946750031122, 0, 5241, 4, 6, 20, 0]
  - [53, 19.289274033898366, 1.9959295160348223, 3.5676906568168945, 0, 5327, 5, 6, 20, 0]
  - [54, 19.289274033898366, 2.0422771737177117, 3.5688433805535404, 0, 5433, 6, 6, 20, 0]
  - [55, 19.289274033898366, 1.9852151473391515, 3.33142351834426, 0, 5523, 6, 6, 20, 0]
  - [56, 19.289274033898366, 1.915335371332136, 3.379880993716938, 0, 5633, 6, 6, 20, 0]
  - [57, 19.744797762171107, 2.713299469486614, 4.05120646646538, 0, 5726, 5, 6, 20, 0]
  - [58, 19.744797762171107, 2.226211586612262, 4.221783330455593, 0, 5821, 5, 6, 20, 0]
  - [59, 19.744797762171107, 2.5407257467435365, 4.383714759743515, 0, 5935, 5, 6, 20, 0]
  - [60, 19.744797762171107, 2.711025716739026, 5.036289417836484, 0, 6024, 7, 6, 20, 0]
  - [61, 19.744797762171107, 1.7953005563939268, 3.4473069545140462, 0, 6116, 6, 6, 20, 0]
  - [62, 19.744797762171107, 2.143374603742665, 3.5156397408069977, 0, 6228, 7, 6, 20, 0]
  - [63, 19.744797762171107, 1.917863265789386, 3.6531096771996077, 0, 6322, 6, 6, 20, 0]
  - [64, 19.744797762171107, 2.210233849314818, 3.486560722318491, 0, 6409, 5, 6, 20.01, 0.01]
  - [65, 19.744797762171107, 1.7408058234243022, 3.3742662332460345, 0, 6520, 6, 6, 20, 0]
  - [66, 19.744797762171107, 3.1545431215591764, 4.097737975158467, 0, 6600, 4, 6, 20, 0]
  - [67, 19.744797762171107, 2.702603750724589, 3.8965117930001605, 0, 6700, 3, 6, 20, 0]
  - [68, 19.744797762171107, 2.7131345691258106, 4.000468032383398, 0, 6800, 4, 6, 20, 0]
  - [69, 19.744797762171107, 1.697185107808886, 3.4088946011646724, 0, 6900, 3, 6, 20, 0]
  - [70, 19.744797762171107, 2.57033862301791, 3.9019745252925113, 0, 7000, 5, 6, 20, 0]
  - [71, 19.744797762171107, 3.001607096911742, 4.574385515578141, 0, 7100, 5, 6, 20, 0]
  - [72, 19.744797762171107, 2.000847460158965, 3.734113506196712, 0, 7200, 6, 6, 20, 0]
  - [73, 19.744797762171107, 2.6325630344921978, 4.840732967631774, 0, 7366, 10, 6, 20, 0]
  - [74, 19.952725289868795, 3.2116279704964708, 4.8854455431255515, 0, 7415, 10, 6, 20, 0]
  - [75, 19.952725289868795, 2.599491228880619, 4.365659294562565, 0, 7500, 10, 6, 20, 0]
  - [76, 19.952725289868795, 3.4139302035274337, 4.974549496845223, 0, 7600, 9, 6, 20, 0]
  - [77, 19.952725289868795, 3.313715802146262, 5.074960196370222, 0, 7700, 10, 6, 20, 0]
  - [78, 19.952725289868795, 3.3898703633483067, 5.016560998017151, 0, 7800, 9, 6, 20, 0]
  - [79, 20.635759841685775, 4.236341316778616, 5.886043158235106, 0, 7929, 7, 6, 20, 0]
  - [80, 20.635759841685775, 3.982924305416083, 5.563567791553011, 0, 8023, 8, 6, 20, 0]
  - [81, 20.635759841685775, 3.629155141296314, 4.968772616885557, 0, 8126, 7, 6, 20, 0]
  - [82, 20.635759841685775, 3.374374655820771, 4.683810060606355, 0, 8223, 7, 6, 20.01, 0.01]
  - [83, 20.635759841685775, 3.0454313166716, 4.827737656964028, 0, 8320, 9, 6, 20, 0]
  - [84, 20.912207977054553, 3.914289398274725, 5.718230788273768, 0, 8413, 7, 6, 20, 0]
  - [85, 20.912207977054553, 3.15674717248605, 5.812933894867289, 0, 8511, 8, 6, 20, 0]
  - [86, 20.974480217597254, 3.2367944206223935, 5.513454496030449, 0, 8640, 6, 6, 20, 0]
  - [87, 20.974480217597254, 2.525476009876123, 5.128486921553737, 0, 8724, 8, 6, 20, 0]
  - [88, 20.974480217597254, 2.4547562431444856, 4.574416574497902, 0, 8816, 5, 6, 20, 0]
  - [89, 20.974480217597254, 3.2549025976553905, 5.297128321407454, 0, 8912, 8, 6, 20, 0]
  - [90, 21.110941444738444, 2.588816253949523, 5.015252451357067, 0, 9001, 6, 6, 20, 0]
  - [91, 21.110941444738444, 3.4425375734496195, 5.409483549545763, 0, 9100, 6, 6, 20, 0]
  - [92, 21.169258999318217, 2.8926695614142117, 5.023117967087322, 0, 9201, 10, 6, 20, 0]
  - [93, 21.169258999318217, 2.2084837495955556, 4.3954095609872015, 0, 9300, 9, 6, 20, 0]
  - [94, 21.169258999318217, 2.8678608852314564, 4.500345549789478, 0, 9400, 8, 6, 20, 0]
  - [95, 21.169258999318217, 2.782128776433945, 5.02046305697873, 0, 9500, 7, 6, 20, 0]
  - [96, 21.169258999318217, 2.2997999373459272, 4.601633977514283, 0, 9658, 8, 6, 20, 0]
  - [97, 21.169258999318217, 3.009072516847051, 5.138530406654538, 0, 9765, 5, 6, 20, 0]
  - [98, 21.169258999318217, 3.0188986518499616, 4.835042185143382, 0, 9885, 7, 6, 20, 0]
  - [99, 21.169258999318217, 2.6299366347156767, 4.526942503522287, 0, 9966, 6, 6, 20, 0]
# checksum 5066a177ac30e46f
