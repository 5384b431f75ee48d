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

rng: 2872402075904412752 6462798180954026143 18378838762613360922 16959148085622737991 10964867145156271584 18040666348761564989 6773970505688302380 3319905798924781273 13679784994490327937 2418672983162343645 2958794990248831059 5295804567504906064 12054502147235700267 6384744498162182199 6414892679295692324 2467941691984345299 9082756002342283407 1373557341341299449 16864531991458313566 15671975277387509464 14928744739731227575 1919542468203256670 3416286382665339579 10732237685435174860 12695274886856200112 6996353338844363 11796767844233121472 14191296015130552704 9806061978854845188 9515336835987132173 7029506399343053645 10595305842509911084 7132354746263593730 5474918808385463216 10152681214006929636 9990953894794963691 5423511338790518013 12878078961010640588 14856608328780507237 5029485366093599018 804240275542384630 9877634117373177971 11949361958873959454 11548479747482456550 14312520954976725783 5199084159170505424 1649589740223556507 18363993322454925353 16321678330112973816 13364146620589087538 10005787048535471842 12110100484388433589 10660055560150866448 4816776301361220474 13224569097376265716 8856208905531757813 10824963368094061930 11428915528314223451 2167283139895011095 14847321038125392957 9284389807788147309 992059182462669268 11803905626866688539 6927964963148196315 3136783716412318741 6785148959796573090 7043227254811855735 15080065418512469471 13660321052290218815 1477797465391619706 5220603696406482088 334228085277682520 16837900784778291784 9175340116434149393 14588436416158116658 1508150691703919748 9204497302837765584 9713932963311999822 6656358584595772034 12394501191306477856 6054930793547194643 17176204515806196001 14837278199919377133 17089397078371266025 5991542441387846269 5702379153292864759 15250111893786265962 11509949253638133031 6111932044110558601 3754100280657475149 653117877700979907 8047053816745522517 3380031015739595665 5762269556832584391 17236361484512042459 3664862354312014189 16689174078981705739 17467759159578481652 6790924252682545767 15224101037616538051 15810787310789562811 11672743971542122872 16072651510096328084 12185704574662466805 4014275118254917844 8362699090704087866 7429799790283680941 12113811547352985459 1625326935778401983 18047151026502225770 4816130240407359524 17244389291390704476 6062714229503677192 17901350763710911550 5613950433256026010 5043339001807755566 8036427104574303627 4209423156470495678 11878701895055742518 12076543511562722499 7623504470994303175 3293719544807244877 7377235490567740797 16630822288454611045 2950834766155173696 15386048254885101739 3877808130162144171 15277427220304152658 4710959628329257410 14218856968285663749 16231258388038598267 2849040090396597162 14082203962224959731 1075358640220626422 18169332182361969549 8480442726174966516 15119013707554758949 12417632226109330777 17485846836983059250 14335248115154531886 15403028106078027918 16477989740981265960 14139473605067188292 4193602782652960183 11395738298454444730 4800802808673824310 11012100102815752795 15982099105296224612 13781577830584978444 12510480899192914966 12887577062505499869 9528679943734897612 7896928169196674304 2734255074542637221 18374333443752746613 13017247876353624906 11713789965609158711 16439544344078459483 3364989958084867925 13261205495629788084 11400488248376817782 10784417033761774943 15545040507173931055 11744556894344467022 6928617430974874214 4471066605062866789 10230265215003080199 14965773590412428327 11693161464947774564 6771546225377916942 12296739781399134417 13324116960560105292 8997856103911826782 9742633919541365869 18312360293014739598 14627356571208616679 11455146872642535630 2896833519325569286 1971898967002416842 14080244538682734141 16170336933852193887 7169512227906238503 1696833778378693390 10851490568423214832 8248884774356805881 2248389478766626676 4014814530947753109 7735578350191347429 9387322216370413378 13020312630658155417 16485420387001703259 10480276447272844227 4976381622241363199 12664830322687489334 1451963651427886232 15972920850435583740 4500832424599265071 9678523903927385695 17297284714185932727 14835808296316640897 14706648128775316380 14070158530966141336 18293135039651907699 15848670769099658758 12708491737962967136 4738608219867511088 10651183867288049219 2107400089176510869 2242145415418984891 16400629558308472444 16911367278223666420 18379046965950841153 3090547328222135020 9660203318668132483 12384053490380688911 3000496719652138154 10325651002604940776 11046639749259714210 6940035905555706064 2565164171005664172 3632185700214578575 16773868263724677672 16498277945773929941 4118366824184573910 7217818903544458855 16978836295368538725 3079739458409427883 4078062753794282503 8191593857254545743 1579246331483320651 17975695841108429516 13807958905209657840 13653004296701826778 4934482063040445052 1986928971376430884 5258468866001516527 2744147950898525587 3839134872248827895 3948619796411749910 8623848779140878952 8499015263791482240 7471431804947640024 13810922964734104753 2669329178285277305 602424437433552445 14135415544448613466 17994786295263894138 9033452961039824477 5087276567039629376 14554912439288721624 1414587463302540857 6384726928115074673 4108510906886082768 1998521560307578368 7271078524484761367 14248056129437958082 9457703830261977131 7477825847000137083 15549784417067482626 4906885706187494878 7240852907372445962 5513827037608123047 6803580471836448488 10398438336488543709 6833000387655078051 15558478461085913993 12001350865795256201 17631188307927526002 10495948322941342280 12944171265012341696 8783620759929193684 2039965652141212424 10105840073829271952 3251641621973277254 5586362084905176780 4338052222830641613 8079869324837933905 16939396536761196454 12065243846094607571 4409201009414056312 7603364255061705126 2411927354234662226 8999377522257236865 11666195609409198670 10734465669135854954 13586435336087027970 4101011277993648740 10860744021116064193 766224069788370024 14098880640583046878 14134277230674169991 4939047514934427220 781949958742697170 16900859445976763482 2343555059728376607 11228509927145904711 11604085474714826426 887094185404777746 13373345398196044547 2133288108470540304 10963960999504638391 9197575267632624845 9274979453256474916 1400948134980738288 5302027537316952991 7238036536778303173 11170874371791693569 3464000156989090705 14517782715193685062 9593221675901528167 7249210335465499796 13296434792103169378 61
next_genome_id: 10100
next_species_id: 103
threshold: 4.200000000000001
innovations:
  next_node: 14
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 22], [0, 9, 16], [1, 5, 1], [1, 6, 6], [1, 7, 13], [1, 11, 20], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 13, 26], [3, 5, 3], [3, 6, 8], [3, 7, 23], [3, 12, 24], [4, 5, 4], [4, 6, 9], [4, 7, 12], [4, 8, 14], [4, 10, 18], [7, 6, 11], [8, 5, 15], [9, 6, 17], [10, 6, 19], [11, 5, 21], [12, 6, 25], [13, 7, 27]]
  splits: [[0, 6, 9], [1, 5, 11], [2, 6, 7], [2, 7, 13], [3, 6, 12], [4, 5, 8], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18604111639590232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.894809656312428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2390432525117143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6022782314526828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27770613940089284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04015910784836779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.1694103378840779, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9886838252222916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18604111639590232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.894809656312428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.1817001229027415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3082621236169805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5001462713806578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4425015402616004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0856484714495998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6022782314526828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.466702275126359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5516656620394232, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.43669083403626463, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2390432525117143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6022782314526828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18604111639590232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.123439090906126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.3137644876855603, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6361061064311944, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9737965465427934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4070558185724842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9234075295045333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5001462713806578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4425015402616004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6960118393555675, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.7271190330334913, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2390432525117143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6022782314526828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.103255731445201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2934118370810297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.123439090906126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.218540689146542, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.7271190330334913, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.048791137456404, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1201592403760747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1021966561558596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.253973232448267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2691787838287646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.073414767778733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6299620167447287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8668505590521015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2889226730196595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5001462713806578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4425015402616004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.479361783312104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.612300073757609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.120747972775698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5239316153717002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3317659078531536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4889422462780985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39738690257892395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33046455215981924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7550528333209682, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0795780521612635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4425015402616004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4398723415062635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5410820666177447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30496407940674775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9155929554462106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5783289195643375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.168010218825979, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.576799336309621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.867866130624293, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1943680502977623, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9866444841543094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.442067769035255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6022782314526828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45281115206269545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4425015402616004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.123439090906126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0856484714495998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.7271190330334913, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2640830926564528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8667813703211529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25874797340557604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8179107347372034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18604111639590232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.894809656312428, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.3084097155802406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5091343298953395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0447737472269805, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1224563307171134, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.08788331656304596, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3711682929211255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06176172434520155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.4484635810980147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1611846033494595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7622559108483422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.405613069401723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11358355409832455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0077063530575234, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.2827381763195724, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -4.391562042991223, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6745324869088951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06176172434520155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.2827381763195724, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.506887230885565, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33729096279543835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3711682929211255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1223126127336753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8414853375051883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03153988112934086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06176172434520155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23926759676524512, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.4484635810980147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2401533915451215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0845548196550565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.597828280661717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5864167784533525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7814089578521202, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.180349550650414, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -4.391562042991223, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9089210536370804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5647696493229324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4608870618552613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078458571619827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.2827381763195724, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7496758140140511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3711682929211255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8316353617604877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5463255931407631, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9393403783708099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06176172434520155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.4484635810980147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.028797960408792, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.501887828554624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2295536738892356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.352126211787587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8488776852287063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.388649974577161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078458571619827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2751217019419956, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.8316586194176825, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33729096279543835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7622559108483422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.352126211787587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6060845569165731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4049100074821066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078458571619827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3925501038370687, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.8084007414325243, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -4.391562042991223, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33729096279543835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6308373870120405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8977846168460694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03153988112934086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078458571619827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1242814778628345, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.0003176877644603948, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.2870704229664045, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33729096279543835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7622559108483422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7236128380575243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.142674553513002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2881055729558795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5096414597764938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5864167784533525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0077063530575234, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.141602294194286, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -4.955137752705964, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1087992473719104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47675908901597286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3078458571619827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.3710260648683346, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.2698594992256, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3711682929211255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.286819398880974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.286714027035695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.388649974577161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5597019021730303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08417990411377721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0077063530575234, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.44353270580054693, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0299884901858727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3711682929211255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567439494590107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0747455311124883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06176172434520155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.141602294194286, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -4.734391203817997, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4613814651758044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1087992473719104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.065411748959269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03153988112934086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8217949943427016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1242814778628345, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -1.2827381763195724, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.654620272860264, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6219520639772937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.206986669864219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8217023127133086, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6219520639772937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.058096358364992, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8217023127133086, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.007730059373192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.633548357904839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44720667032317524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44629246189951627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7402800636384574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.149956814142858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.012043016332578, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.306633027811484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.690127969321343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7402800636384574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8026880579088795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8217023127133086, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6040386941619268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34295118013254033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03885539180774955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.149956814142858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9401344397435654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058116875427373, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1596059413189295, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.34192001337120237, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.430885679769866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07415725207885332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13368486640926047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7276439462986667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.232620856668628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2367705377780704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1421635358418731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7201653627438144, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.690127969321343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.556916737605075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16407476989944747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13368486640926047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45352386751912044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.149956814142858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6354349843856684, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.004774577066743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.781715476022548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20336649399264226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7874682281243649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05604142261332279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6855097634333256, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.9464554325626147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6620515116850779, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.690127969321343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16924257930234482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45097239173308873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7402800636384574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3856122389851433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058116875427373, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8453322506137166, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.004774577066743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.2533659452297075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20336649399264226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7874682281243649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6855097634333256, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6620515116850779, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3952091326872957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9371284655536394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.206986669864219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.004774577066743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.561590982187516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.662353490146388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8681553629872119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7874682281243649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1449888415183036, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.9464554325626147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6620515116850779, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.004774577066743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.052978501004977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2353841934180547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20336649399264226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.198634297991536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09094901792852472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7827581618520165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1422701584016797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6855097634333256, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.9464554325626147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6231807397034839, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7078171221564453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6707340960182457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9794484968500518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43149967660660987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058116875427373, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9725988364568843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.276873551427588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3900703070785376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13368486640926047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7874682281243649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.149956814142858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8313619389791607, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.0883113716570248, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7372793101186511, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3389665317890471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.052978501004977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6583100464582687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02398175121642053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13368486640926047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7402800636384574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8297087188414678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6855097634333256, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2676611916082898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.690127969321343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0180655480316738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390234961181978, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.041474979244064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.149956814142858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058116875427373, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5788120912298915, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7724834263117734, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7147759194578042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5095732688833614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41393889713679544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 2.499139503642604, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6620515116850779, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.004774577066743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.052978501004977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2169985048162242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20336649399264226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0940287032498914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1994818684918207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2313165611120147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.837294379557558, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.9464554325626147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7375725068705102, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6219520639772937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956309887668957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8321423383873425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20336649399264226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0311293568391289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.695217350377334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3956748472478644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6855097634333256, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.9464554325626147, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8217023127133086, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6219520639772937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.206986669864219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.033977092328422, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06978877438440097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2188401043198579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7408792097547384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9261857017583703, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5464517838808756, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6692461308827352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1113715272721105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2663911040549121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.607497446491435, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785708548173518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06978877438440097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06673350552742341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9225062768113431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9130733037622578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.956006055716287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9208521003459477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12600083109879673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4039086015909511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9509441598619076, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9820975219330406, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0720204369709103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24269690931958465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6635905237990689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06673350552742341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9509441598619076, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.92841757710283, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1565490661652248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4940077052331433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785708548173518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6195400715019839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9480178128575892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1022567773767977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4329003392809578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9820975219330406, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4611122710970366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4094826758062834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785708548173518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12600083109879673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8617080319892405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7313380165267825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2721783668964779, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.254065118727143, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1565490661652248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.458650934098933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785708548173518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7796269469274895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9480178128575892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1896856094092554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7510534871811638, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4452118019477478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5490239980686411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1226539258064505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06978877438440097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.878660117988849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.458650934098933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.785708548173518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06978877438440097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9480178128575892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9169574365833542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.33460609800828445, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.561534830751858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2468232145313236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9863354905601565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8145477397776228, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.4249512074840842, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4878179487369603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2649628847803671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2522008945597797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6494768793624313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14012268498659508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9329047832671099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.564092965271822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.139197412002097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7524212577872876, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4878179487369603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12250523036103478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4546190588874686, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4878179487369603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6638579111252483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.392364302047921, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9556290558080032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4258327396372932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1101083747751956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39878569992862417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48747683595551333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6799356682179603, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8738060198659023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.13925123645745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6969544703593179, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2522921645110159, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4830829834634693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.837723617161861, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4878179487369603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8116567954613032, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6013966598165839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.822288909898502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.3962934183584197, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.7609381377496878, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2775856757376876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.697652453968109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.667723636258169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16144365479906247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5286463316276044, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1675162777089767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7093169003532803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.819243548081984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42182742868474105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8188509513488762, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1259468404737367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1468964825317682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.154090775817597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.9304366172217291, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.745042773890254, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.704885984391002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.418779730951129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0361322738334387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5295835866028051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1866049667068654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0074559751423364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.273123467944445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42182742868474105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34005227274707184, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9784727172317881, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1259468404737367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5393204780180376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4537805378678474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.819243548081984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19841676790641305, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.9304366172217291, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.934073909910457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0682157976974889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3012413891888963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.988717909601307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1027025185215467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.7175753045750115, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9874751465842015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.058945608010914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.988717909601307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7298240223105968, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 1.610538188449345, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.934073909910457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4445679105955085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.058945608010914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.402039176416052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.05465353008921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20128192981037493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7093169003532803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.819243548081984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09952675986187431, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.9546238010769679, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0804844814659949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7093169003532803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5336323952398954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.877371802727574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7438935503891819, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2832733941942136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4659459459529431, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0682157976974889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7569346757228335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.976331404371779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.457544610965394, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1259468404737367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9933462010432123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0214338793350968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0332496166676064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.104629823432437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0681487314850049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.008392666686723, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.6708547642774128, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.944643807275002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7093169003532803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.819243548081984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.7937304609887036, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.934073909910457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4460580131864563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22212053694967082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.058945608010914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4588425176790185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05702947125350355, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.457544610965394, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.657139289654117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7114976632439429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7569346757228335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.036377691725434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.546269696979504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.457544610965394, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.773476602875598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33756741926503897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07189075489419411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7569346757228335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.418535066335221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.148644781469886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42182742868474105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.1018313600657126, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4140121693097973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.149230093573987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.667723636258169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3453966972001117, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.0889953744844647, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2191156396064278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6810942635236548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07189075489419411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7569346757228335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.115751155028917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18976594161901844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5223253230248357, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.457544610965394, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2306010425336034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.934073909910457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1986130725378008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8667903636371739, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2624448641244965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.667723636258169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16144365479906247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6708544026864536, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: 0.5065091539178055, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6913789362376429, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44008754408715417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9751374832687643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32907952421998643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8145379303974434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34663972231983353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.8634432608958601, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.055037716101589, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44008754408715417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0565613463468595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32907952421998643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8145379303974434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34663972231983353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.8634432608958601, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10204807924555076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.572617134500216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32907952421998643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9897242734487844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35699425573973254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.830963282140692, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.8634432608958601, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44008754408715417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1904005062433516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32907952421998643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37480035891123076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34663972231983353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.8634432608958601, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44008754408715417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.572617134500216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32907952421998643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8145379303974434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13277923651135926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34663972231983353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.5171367213015043, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.732740086594754, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30961717590376336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.572617134500216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6226606946082072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8145379303974434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7599701243752064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5470607484008949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34663972231983353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.174467223745557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15675522350523186, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.8634432608958601, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.083093091585698, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2990268360366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0503139766286231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2345320989442625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0242732397381262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17548576272351313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2128459263783669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8351304241885793, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.2619654531119159, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2990268360366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.012388979500856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743377976983285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.114002370157447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.082157430714303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17548576272351313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7328586647111278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.37731423841784484, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2990268360366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0503139766286231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743377976983285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.114002370157447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7083076143682083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17548576272351313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7328586647111278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8133114287725909, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0956187766048426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0503139766286231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8743377976983285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.114002370157447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40721800325923685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17548576272351313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7328586647111278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9888040584200395, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8133114287725909, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2990268360366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0503139766286231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9095547085404345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.114002370157447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12852934692781925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42000101251569677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7328586647111278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
      - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.8133114287725909, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10081, 10082, 10084, 10085, 10088]
    representative:
      id: 9904
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.758461255729681, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.663436442401344, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.24620981797423075, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.12696073657434365, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6160617898309599, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.413683424480237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.104653803876878, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7562187143996231, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.4531065077957748, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: 1.3663041931526732, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.29966226135246843, enabled: true}
  - id: 88
    best_fitness: 10
    last_improved: 88
    created: 84
    members: [10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10089, 10090, 10091, 10092, 10093, 10094]
    representative:
      id: 9997
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.05141573913356978, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3279484908390744, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.239836749170932, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.8651385914291723, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3428705640285124, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.49806697835870706, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0077063530575234, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: -1.141602294194286, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -4.391562042991223, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 91
    created: 91
    members: [10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10057, 10059, 10061]
    representative:
      id: 9931
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6219520639772937, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.15603580947675, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0831776817729568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1611908100834343, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.963323896749059, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6980836921912861, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.9062254783164392, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9728539557194575, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6819425054105444, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: 1.1545118320672516, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.8421370883895634, enabled: true}
  - id: 96
    best_fitness: 9.62059570239775
    last_improved: 98
    created: 97
    members: [10051, 10052, 10053, 10054, 10055, 10056, 10058, 10060]
    representative:
      id: 9943
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.48550834279748867, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6053458128356914, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8755197904218535, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.051642575413379355, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.857335422439473, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.06978877438440097, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.062328937226921, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5196716169935449, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8671252382055865, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5579542336162362, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: -0.9368811287596128, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -1.2959911631124144, enabled: true}
  - id: 97
    best_fitness: 2.0088163043633758
    last_improved: 99
    created: 98
    members: [10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10077, 10080, 10083, 10086, 10087]
    representative:
      id: 9983
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7883048675293498, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4878179487369603, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9957204855469155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3575488467107504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0658779769345472, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0656085094750534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.946518988380337, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.45765031856314065, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4542808169101107, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3031824603034572, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: 0.25933108428698337, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.9653291250569758, enabled: true}
  - id: 102
    best_fitness: 1.3840119127695378
    last_improved: 99
    created: 99
    members: [10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.2990268360366057, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0503139766286231, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8743377976983285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.114002370157447, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5864303653457492, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9056294264506777, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7954690653997065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.17548576272351313, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7328586647111278, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0467504116674524, enabled: true}
        - {innovation: 10, source: 2, target: 7, weight: -0.028301125357901524, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -0.8133114287725909, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 270
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05185903155576965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1984728790716013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47867079891825615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11146429138599022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8158926752874283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6546373566970092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7490945635972295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09569883096438758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8044944701128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29811270093073294, enabled: true}
history:
  - [0, 4.818979867733136, 0.09049069830213707, 0.5328428018764809, 0, 97, 1, 5.7, 10, 0]
  - [1, 4.818979867733136, 0.09822124039292128, 0.5181136918443262, 0, 100, 1, 5.4, 10, 0]
  - [2, 10, 0.4463131167483554, 1.368210316779939, 0, 270, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 1.2570543334162807, 2.0958571943922366, 0, 300, 2, 4.800000000000001, 10, 0]
  - [4, 10, 2.088994835303304, 2.924547470277123, 0, 400, 3, 4.500000000000001, 10, 0]
  - [5, 10, 1.8621175946427118, 2.344146866787798, 0, 500, 2, 4.200000000000001, 10.01, 0.01]
  - [6, 10, 1.9406654048977063, 2.5898627430896526, 0, 600, 3, 3.9000000000000012, 10.56, 0.5]
  - [7, 10, 2.19017861376574, 2.9452983098777032, 0, 700, 4, 3.6000000000000014, 10.3, 0.3]
  - [8, 10, 2.4705294136388383, 2.9318339536510516, 0, 827, 5, 3.6000000000000014, 10.52, 0.48]
  - [9, 10, 3.414292854719622, 3.486136179022688, 0, 900, 7, 3.9000000000000012, 10.9, 0.63]
  - [10, 10, 2.344542731608291, 3.153771779442868, 0, 1000, 4, 3.6000000000000014, 11.51, 0.89]
  - [11, 10, 2.854932019024353, 3.1218526487968994, 0, 1100, 8, 3.9000000000000012, 11.12, 0.71]
  - [12, 10, 2.699100666707729, 3.2170626734139804, 0, 1200, 6, 4.200000000000001, 10.85, 0.68]
  - [13, 10, 2.5856648948377186, 3.03260929167623, 0, 1300, 7, 4.500000000000001, 11.1, 0.68]
  - [14, 10, 2.705273354685448, 2.9379992242687094, 0, 1400, 5, 4.500000000000001, 11.11, 0.75]
  - [15, 10, 2.295992022300409, 3.0942286985053675, 0, 1500, 8, 4.800000000000001, 11.17, 0.7]
  - [16, 10, 3.305883734230175, 3.1822671440648413, 0, 1600, 7, 5.1000000000000005, 11.2, 0.83]
  - [17, 10, 3.3406385603119246, 3.7235854857666353, 0, 1719, 4, 4.800000000000001, 11.72, 0.96]
  - [18, 10, 3.07152706253797, 3.3678726506390406, 0, 1800, 6, 5.1000000000000005, 11.37, 0.91]
  - [19, 10, 2.7657603180223034, 3.1378430126312065, 0, 1900, 5, 5.1000000000000005, 10.94, 0.77]
  - [20, 10, 2.8580216878536646, 3.2362394859108794, 0, 2000, 4, 4.800000000000001, 11.24, 0.76]
  - [21, 10, 2.487132198184742, 2.872609989065772, 0, 2100, 6, 5.1000000000000005, 11.54, 0.89]
  - [22, 10, 2.6342916022730605, 3.146875421202428, 0, 2200, 4, 4.800000000000001, 11.76, 1]
  - [23, 10, 2.6059103861002444, 3.1458593544842612, 0, 2300, 2, 4.500000000000001, 11.99, 1]
  - [24, 10, 2.5679762800862456, 2.8826441606341793, 0, 2400, 3, 4.200000000000001, 12, 1]
  - [25, 10, 2.5940785986780255, 2.928463521704459, 0, 2500, 4, 3.9000000000000012, 12, 1]
  - [26, 10, 2.392817438895872, 3.0301889812043896, 0, 2600, 5, 3.9000000000000012, 12, 1]
  - [27, 10, 3.076886280650837, 3.4239884159163028, 0, 2700, 7, 4.200000000000001, 12, 1]
  - [28, 10, 2.8335363437832, 3.2496576101571937, 0, 2800, 6, 4.500000000000001, 12, 1]
  - [29, 10, 2.755356469677464, 3.3092705636067734, 0, 2900, 5, 4.500000000000001, 12, 1]
  - [30, 10, 3.7340156931727533, 3.672892864259782, 0, 3000, 5, 4.500000000000001, 12, 1]
  - [31, 10, 3.575722143389903, 3.867450216642691, 0, 3100, 7, 4.800000000000001, 12, 1]
  - [32, 10, 3.6499945513205767, 3.8296577746236005, 0, 3200, 5, 4.800000000000001, 12, 1]
  - [33, 10, 3.461629604084348, 3.6489554162792985, 0, 3300, 4, 4.500000000000001, 12, 1]
  - [34, 10, 3.3984038852934004, 3.385979444373921, 0, 3400, 7, 4.800000000000001, 12, 1]
  - [35, 10, 2.9174017728008836, 3.3302986568031825, 0, 3500, 5, 4.800000000000001, 12, 1]
  - [36, 10, 2.614715541690245, 3.5448303163531616, 0, 3600, 7, 5.1000000000000005, 12.01, 1.01]
  - [37, 10, 3.684861444570581, 3.752766300692718, 0, 3700, 4, 4.800000000000001, 12.09, 1.09]
  - [38, 10, 3.846062708377665, 4.153556531700505, 0, 3800, 4, 4.500000000000001, 12.22, 1.22]
  - [39, 10, 3.440160674516161, 3.513466462535926, 0, 3900, 3, 4.200000000000001, 12, 1]
  - [40, 10, 3.377146996598065, 3.4948868357909255, 0, 4000, 5, 4.200000000000001, 12, 1]
  - [41, 10, 3.013355158529827, 3.5482659022522456, 0, 4100, 7, 4.500000000000001, 12.02, 1.02]
  - [42, 10, 2.9466218197639984, 3.227696917208323, 0, 4200, 5, 4.500000000000001, 12.05, 1.04]
  - [43, 10, 2.886992950237804, 3.2017704982784503, 0, 4300, 6, 4.800000000000001, 12, 1]
  - [44, 10, 3.1974982574618798, 3.3207944648781975, 0, 4400, 5, 4.800000000000001, 12, 1]
  - [45, 10, 2.7658962514185554, 3.230710815759652, 0, 4500, 6, 5.1000000000000005, 12, 1]
  - [46, 10, 3.0500189754506515, 3.533877262920346, 0, 4600, 5, 5.1000000000000005, 12, 1]
  - [47, 10, 2.878456464331123, 3.3985293859867216, 0, 4700, 5, 5.1000000000000005, 12.01, 1.01]
  - [48, 10, 2.978981395077147, 3.1861033068571727, 0, 4800, 6, 5.4, 12, 1]
  - [49, 10, 2.366775793330032, 3.0182711707168894, 0, 4900, 4, 5.1000000000000005, 12, 1]
  - [50, 10, 2.8665306990823303, 3.303205879537152, 0, 5000, 5, 5.1000000000000005, 12, 1]
  - [51, 10, 3.1569793592113022, 3.214494410066051, 0, 5100, 5, 5.1000000000000005, 12, 1]
  - [52, 10, 2.8809995692412405, 2.76074084997806, 0, 5200, 4, 4.800000000000001, 12, 1]
  - [53, 10, 2.2678218311527005, 2.5828168585853115, 0, 5300, 5, 4.800000000000001, 12, 1]
  - [54, 10, 2.82191335472306, 2.8148159780800284, 0, 5400, 5, 4.800000000000001, 12, 1]
  - [55, 10, 2.6381917212476935, 2.848183230205437, 0, 5500, 5, 4.800000000000001, 12, 1]
  - [56, 10, 2.347031272846102, 2.6812755293720496, 0, 5600, 6, 5.1000000000000005, 12, 1]
  - [57, 10, 3.015272749272502, 2.932739539571928, 0, 5700, 5, 5.1000000000000005, 12, 1]
  - [58, 10, 2.4154124587974866, 2.933059077679199, 0, 5800, 4, 4.800000000000001, 12.01, 1]
  - [59, 10, 2.858609863233322, 2.624095112695763, 0, 5900, 4, 4.500000000000001, 12, 1]
  - [60, 10, 2.259616247283852, 2.6000594890792454, 0, 6000, 6, 4.800000000000001, 12, 1]
  - [61, 10, 2.901186988174609, 2.7984613383797936, 0, 6100, 7, 5.1000000000000005, 12, 1]
  - [62, 10, 2.53252537904006, 2.6000309232010315, 0, 6200, 6, 5.4, 12, 1]
  - [63, 10, 2.265467192606279, 2.6816324839076557, 0, 6300, 5, 5.4, 12, 1]
  - [64, 10, 2.608290158389464, 3.03523013951142, 0, 6400, 5, 5.4, 12, 1]
  - [65, 10, 2.081943451443939, 2.7761830516976485, 0, 6500, 6, 5.7, 12, 1]
  - [66, 10, 2.248023095430004, 2.5563615414702126, 0, 6600, 7, 6, 12, 1]
  - [67, 10, 2.780456053121354, 2.6775987638122394, 0, 6700, 4, 5.7, 12, 1]
  - [68, 10, 2.275323815562748, 2.539944477847713, 0, 6800, 4, 5.4, 12, 1]
  - [69, 10, 2.787206247284479, 2.9728509407628545, 0, 6900, 3, 5.1000000000000005, 12.01, 1]
  - [70, 10, 2.817873483964198, 3.2338448161987485, 0, 7000, 4, 4.800000000000001, 12, 1]
  - [71, 10, 3.038182670890309, 3.457908694793863, 0, 7150, 5, 4.800000000000001, 12, 1]
  - [72, 10, 2.866487436948501, 3.4731138388587506, 0, 7200, 4, 4.500000000000001, 12, 1]
  - [73, 10, 2.7202099233749597, 3.609696440881471, 0, 7300, 5, 4.500000000000001, 12, 1]
  - [74, 10, 2.885995209922848, 3.358634359392547, 0, 7400, 6, 4.800000000000001, 12, 1]
  - [75, 10, 2.655131896424, 3.6517497698530197, 0, 7500, 8, 5.1000000000000005, 12, 1]
  - [76, 10, 3.357756721967225, 3.7103130603041437, 0, 7600, 7, 5.4, 12, 1]
  - [77, 10, 2.940134370274415, 3.4824242068925124, 0, 7700, 5, 5.4, 12, 1]
  - [78, 10, 3.2101985745239006, 3.5474519466092946, 0, 7800, 4, 5.1000000000000005, 12, 1]
  - [79, 10, 2.6303204859707012, 3.517461376966618, 0, 7900, 4, 4.800000000000001, 12, 1]
  - [80, 10, 3.8022798458401788, 3.858369074953817, 0, 8000, 5, 4.800000000000001, 12, 1]
  - [81, 10, 2.8627458717909, 3.519426578223, 0, 8100, 5, 4.800000000000001, 12, 1]
  - [82, 10, 3.647234255220083, 3.6480326388982984, 0, 8200, 4, 4.500000000000001, 12, 1]
  - [83, 10, 2.851845168011138, 3.4947000988043975, 0, 8300, 6, 4.800000000000001, 12, 1]
  - [84, 10, 3.341196897440311, 3.4679601326878458, 0, 8400, 5, 4.800000000000001, 12.01, 1.01]
  - [85, 10, 3.221729054807, 3.5504578945664806, 0, 8500, 4, 4.500000000000001, 12, 1]
  - [86, 10, 2.847314276274289, 3.256769891890189, 0, 8600, 4, 4.200000000000001, 12.01, 1.01]
  - [87, 10, 2.8714770549708084, 2.945105610566075, 0, 8700, 5, 4.200000000000001, 12.04, 1.04]
  - [88, 10, 3.048348412709627, 3.2374450712249296, 0, 8800, 7, 4.500000000000001, 12.03, 1.04]
  - [89, 10, 3.685106815815472, 3.3458025877075577, 0, 8900, 6, 4.800000000000001, 12.01, 1.01]
  - [90, 10, 3.3689030238610447, 3.7237631717045927, 0, 9000, 4, 4.500000000000001, 12, 1]
  - [91, 10, 3.93938595053163, 3.948578572554079, 0, 9100, 5, 4.500000000000001, 12, 1]
  - [92, 10, 3.9886145830991127, 3.779029354746372, 0, 9200, 5, 4.500000000000001, 12, 1]
  - [93, 10, 3.798494565363967, 3.9428252642130497, 0, 9300, 5, 4.500000000000001, 12, 1]
  - [94, 10, 4.117358704555054, 4.031163347928208, 0, 9400, 4, 4.200000000000001, 12, 1]
  - [95, 10, 4.723941014347918, 4.129725671174865, 0, 9500, 4, 3.9000000000000012, 12.01, 1]
  - [96, 10, 4.454991294860704, 3.971779091259573, 0, 9600, 4, 3.6000000000000014, 12, 1]
  - [97, 10, 4.366580499444885, 4.297329208327414, 0, 9700, 4, 3.3000000000000016, 12, 1]
  - [98, 10, 4.086748822141143, 4.267716623259825, 0, 9800, 8, 3.6000000000000014, 12, 1]
  - [99, 10, 3.869015705475117, 3.961204068508827, 0, 9900, 9, 3.9000000000000012, 12, 1]
# checksum 3e571b902c843954
