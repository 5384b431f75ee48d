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

rng: 5191854850665973521 1754636014783591027 3589060951300523456 121008944538200630 7196393284319607111 11538762459624001454 3817612872227449603 11441553163777654805 6571657924804101870 10230302864871193626 2435799072491044013 10283730494372846180 15057544808151252987 18165616587118762100 12109846129074327023 4347439699714645392 16101010286760211345 14208783383075282560 15646969485497155669 6745561050092555342 3288919864171685642 10418709135029450541 17751255455421418302 14797211434193921345 1716452867797748691 4843029317810879911 9187779473238712583 4383241200191648837 6391234721754137596 9837132842996839120 15675030423612924036 7420002795495069643 3069459211700519207 3195949199672245823 4044468548378808136 13208549013703634502 8867125874750123520 12100954766088869378 10392208914703038755 4614395716223572779 6665285281048727802 18285354563843573769 500149137281345230 14932785113881873235 16517025230827144066 15735897640513665022 5788747588805231531 18000607399176849366 12661275782183781459 2397206727374445315 9600682864635324174 12688702732448600805 18043098012908887115 11018268078310190411 15360840479320763078 6068504773623505062 18080089704805912676 17132572002621124724 16248456142528539491 9560510917141030646 3776256699983074545 11015598876774120017 4169081471067050727 12607076692975667716 15294917530910167793 2851846708002775748 1491855783316909768 10891200759189251600 2516417966196268694 8795313531780145863 8739252817398401523 8862689691328799058 4144045209346323879 15766599922885847715 16851428712429604892 9414505451654823878 13194485657953769461 15982697686965883382 6538022306444737872 2690075402702617762 13512545615488857746 18167470072115147187 16705825839955528027 4355215362581679127 8248193029140381993 11078218919388191346 492706400221773058 6868054954157144499 12688202888576825421 6198282606172213980 3267785887119936557 11474817738289157119 862728826808926137 7130833817616675097 3102714577108024847 8354640937712786646 3666640848951184164 9228225005020902861 17008245464892190388 14752929601269270994 10392876063995858900 917918898504107613 15116299332731396751 16482766216001880512 14918653625646226176 10231455366581964611 14678347910196164872 5655872336038655718 10012895748240172764 11997220886362032992 13533554413437582610 5452885567104716256 9395341476950987673 14607588940446058570 9006599500402020110 10611730528594907976 12004885404096678906 13029701353093456264 15377152319730001747 3786812871511138529 14232287186478229774 8308141387655878475 18162911659147169855 4937080961470522163 3076468964844265771 16068963234936714610 7774739418965171823 10986227646465345942 13964932807464671128 4437117036490297181 1192382288684722779 2302158765063799178 7025666591221020478 15527564040141533416 1675122112810647460 3865288383812580056 14373686546807020471 9950012546817150441 14385957896967919199 12507978114755733107 14057895985084993486 8743198182648456513 9211972349292315371 1453305245335548975 5136322026847249759 9112668533754352687 879041983831095623 17917710950787738654 6945816791530312357 4978292500199688698 17760643332949808630 12385663845890019331 4296488954252954904 8695293548962969315 10493114995114217490 6226232838337426000 4411170073331940774 16499086633581600648 15155469396873518156 8416083039898681590 11603224358208211286 15163708757062573499 17315643095584358148 11161429709066570283 7300408921292218866 1771141956821618560 3452178103989428928 3570066045449969449 6838746136241398744 8081676009400926486 11896410937819589271 3844615778287672988 17221537380352387542 12532666793732446751 11502665926878821811 9568371688189063819 13916930881554264117 4443445155309350154 10916468698184989250 6670558269255050241 13733750665124560747 2032883323678690808 7582697495467321045 12486684205176609573 12883474110248965754 17107135388986906720 1501614404852335465 16531601399366338291 7428453298680057457 11675625199291591307 2703819481263956136 1004970290606244107 16927052490220215674 5273281989244467248 8070939965914555761 10667181439584943820 13499580042401630581 2066438309220630982 3178660415822887600 7047715494232927630 11702192305110653550 18159818667199393967 15564167887785508171 4487297108819114977 11132007465487707100 9218072303562734907 3333519820258883782 11521623974348802667 14089107028427238790 5600176416942929258 5005515564986471632 1796594292736230707 14280100438759398286 13821372294633183327 17977684734269450197 1024880128521030597 16952722856991509407 8244171481895441552 14165059179675965408 1515776450985225565 2946588980436780227 6398922469265150013 468474044254161164 2313810271759482809 13298486087958668038 7641837334376555967 16122690929679184110 6043050720515682364 2947803672548594267 2047547370889347396 9068239809095290290 5256407532779946207 10700677712553978893 9969920440215404000 3975871563996491474 15143068163656753487 8578340647679892091 11685754388919537859 129134725499192491 8051814468538070703 1408804334072764135 1431674389095673067 8636669810324698681 18426673180936438516 6377095987080466976 15447312666583977589 765920828544287114 14366107620872707454 13406293485045001259 12314963384595396553 12529186199984918868 4756462777525337880 16059054840696784940 7766610290079370285 3508855775067677081 7609879496012808968 4775208480948950575 14480720464180270524 12448009305890727874 16035604581995819763 11628257930281358364 208958778676922192 10270969967771451824 10336257251754197562 3687871871966730069 2543055061642467498 3401297243051671392 1458507228670133904 1593316092017176875 5325175628855621719 14680264967050689246 2740824579505450589 11271223479024562530 9204376860727774651 13478974559771907454 18031796916820393759 15984056476370382774 17761490998007054551 9440108097113013750 16840658438721451844 17890304224637258660 4210920427429494623 640042737912912242 7539307333096976131 799419254918071491 780297245446167959 5870590192029566351 14229080442194085531 10327612045512265153 17237942002927483491 2813601355056789402 4589336411822863346 4614075494538312606 5000209008484733207 17180904379036296853 14300889351326914534 17075947368420289890 12789881703760557739 5650104599968715264 11976149207189867075 6273344323889612155 10498634533399638930 619111138180803236 9845484024821069894 2028560074983686185 48085892735403349 3425962055757646573 14900941670761209508 15960166655141224959 11363373985190785268 9054009718474147146 13436103506817034289 78
next_genome_id: 10000
next_species_id: 123
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27], [13, 7, 29], [14, 6, 31]]
  splits: [[0, 7, 11], [1, 7, 10], [2, 6, 9], [3, 6, 14], [3, 7, 13], [3, 8, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9103780092615181, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.281229543768367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3564077606146888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8704968801084998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0986362287225224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22963810832804066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08614750342660826, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23837709872176682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2728401057856466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27303517040523245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5528066954642719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4979771147024894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7193021515726697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.433282672242566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0161113171128027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6875188018702254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1556544671901308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1500584430030787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8569270854691861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03240100684611462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4733639286496343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8165957745312068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3225855943187304, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06893211913900515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003460243930894169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44715181306203244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.418788579235875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6485563790124801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5229747381948804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23837709872176682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9178248092275008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27303517040523245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0233664474909574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9864972537160044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40600673382603514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9914154938159212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1500584430030787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6761672594474426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5227514626405239, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5565194693542534, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2963228729393401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7037983381789856, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1565168397192045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18000529746288976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44715181306203244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6602703113205393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24866916051557142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.598294684796465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.852624059104278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5983735352398631, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24437285214356746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47965121813198297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5963516895559262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.003460243930894169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40822503414880773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.418788579235875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4055466858149058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3988652342538312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2245159309102338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24437285214356746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.433282672242566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.038730285954481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11746747931830132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8569270854691861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8037700403483248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03710029465805637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38520119561449445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.125815791954021, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.82099514059207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1211029701941397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0784997058350108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.633909203508551, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2735269588213447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.412925411041192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35833948921655956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19283738808735051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.225285355270481, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.902019481341975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1686934438757985, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2274138830111163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05560416855189021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7259478112316065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.577392162340566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.044313347768200506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271601954494382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2961953106229696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4212427783664716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7544999565182122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42970220938103887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2916902310894557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5822486498559101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8916935977327294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43936178004398735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5819416810743108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5942923816610542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5473367706151988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0528964949968969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.278236216337849, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7344114067662351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7532744670099908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9263860560197704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05939886280658454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29356181131258985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9207873942065414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0716488225742566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3285596667813393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44452145025082435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7393832067364183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23701665313577266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7773238721000748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1523130755110464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8589400758846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7731119803182855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1234396811207745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1873246780846196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1555257755204481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9774030581698507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34170745166008665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4374561576659879, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8309783904091987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7538206869425379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7046352726671845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6363946009663284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0315783681118544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2789099079909868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7932894541059499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.452305597091169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1644680070087379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5183989806750193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7078434429236348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.088423560357042, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29304237711106706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.925794497452014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17104890258385702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7214761234401822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.579047210746582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07843803474851302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5253617268028663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.683901399482394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4593053113319279, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0640769520294486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3635721041271243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1139043736546832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42626693646846125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4985011069288851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6467232833629386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7660706959184744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.165788986870139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1106058889738506, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6982085339802357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36545603755056266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0550962583701913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5605892848674312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7814509728102106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4942219850439241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.893255774006853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7954081655736966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7661348715685994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1288614531946206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4593053113319279, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29272147548061933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.4603959751552225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13379405348418993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.299549726353272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.391509150641638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09477150020944888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.722773181013673, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.682796218019278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.30706185478828807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7941037205448018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9167440640246323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.058231938484447306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4593053113319279, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0142591394972864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3997860137335858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.521141702129758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7293241952966818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36545603755056266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.994933844852602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8527589420762824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1680256508626288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00861928376289911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7497263796920686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7679221004220964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08040938079713444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.254308181345394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48559781290458326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4734324905688377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4131208323963633, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.415991344615696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1221908714956953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5156945657713564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2275302863459226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49241791916207384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3382954938089482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.381966516820632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.725095788296447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31062531260467363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0988064338001173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.479890164864401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9910251276950357, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40515496381890714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4778739709848281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7790303664136005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0406835975856574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4293571237937691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6809452249630434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3595917441433807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.283057872900667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8089010834743566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0169258739107705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.646561469237573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.009757106977897667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27740194882917724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2329866558107003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0518993916716568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3228320978166017, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14785876876969284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.608040190213543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.107499344776697, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3350766891191492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7248717932489149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.094302357126528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.229639716715822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.415991344615696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3983648077741915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4564965303953508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.243027019877835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31730453893736243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2275302863459226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8762603178097085, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5254346583894374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.31279852177529566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.570514848241677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.478708304910249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4173549518781887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0351342463676563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13088092672407478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.543553423981374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9576543255285423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1889433909665979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2275302863459226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37942057255551825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5983693100734807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26382414340994537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6551519700042387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.408378681459161, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2933996214463179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8192138896891842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6894273263817884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.19947377098405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564666938742644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1058682650498992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35697897332069783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18650547404564316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6809452249630434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8433437282409282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06917161673676597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27408654656201037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.67664953382549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1129115449305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2080802530108998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2329866558107003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6505097694516477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34073202277867926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5156945657713564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.608040190213543, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5234384798132905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.991898260334322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10205801286153915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4796586309392872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5377342904970615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1258901386289395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1193723892753644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8486425359471672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.018783721097029304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6022161156634394, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133678107530493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20339211150451436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.563124934536363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4685632857400512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019285624675511, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5794494069639584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6441017496876353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3123030927129242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6697849621469871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8727243303170912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.371029072954129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8089288550774429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.421748869613115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.719850206909675, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10022783387996492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5365686610257805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18000837318703583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.558563362113786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.157217459294473, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.022517863428547225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1808997465568805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10597050766084615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5099978537017477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6319948683499959, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24140985266546433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8988687709134122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1090732819241289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6717533574739017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7380315529906714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5629960797165647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8252802765456974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.926429171736735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6914946224196532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04562434270505111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6557905827879869, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.956649514333269, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6643462848545769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.322871320424994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7669182286750278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6903360631567557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8442000858960492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30758666248302957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5503211582492904, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8137638790151023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.347088154845894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.373375897994966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9575239249115004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.347088154845894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.106413950521361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.262337168178522, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10319457023679468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0015683626462457134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9269136423314822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.268087830661107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38759588693111385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06516677949099486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1592978349231659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.712051139714243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3210562050339212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0275118789207713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9666866445286515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9783594950584968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20502628404425305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04019373363095857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18151875323701483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9666866445286515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.529464421043187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8413877764388289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0795712760053142, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4600895077652379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2739146479683328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9666866445286515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.139815989096801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.852809873573373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.347088154845894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14916132231427004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0584097318931245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3402947100114264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.892184095848607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7158360230186099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21843084591523287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.202761855037761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9783594950584968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1269867329883447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5900815596625417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008308261933909017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7670689973770708, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.892184095848607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3517412851486985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0956919318869915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.202761855037761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.363554633986214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1717921637608906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.262716529969783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12648920205625924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8516841722392834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3061820989790096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7478914324989918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.995519222279205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33974325826783647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8784284560526583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8137638790151023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2061231214549491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36051370062955224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7166208295064376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8461952046760021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6497843810176072, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.892184095848607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5551093604117723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6768206254281959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6978248528812965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6636236270176092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7975263610092311, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3408604947503002, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6719804754387859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5888462051171346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2482124787801663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.324691890924628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6624291114394367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19663556082694855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.30392780251681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6642750072914807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.63819955442521, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.892184095848607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7293435673449012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.202761855037761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47406848673356206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.960342537475881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6464451555055355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7911670339646975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9783594950584968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.030629338436201525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.761246279779483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47706693923352517, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6263475252255716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1603648667190267, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126001463817227, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4428748549518303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07996611510835705, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5766434163141603, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.482169350491772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19105839960146137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3597452123278173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6659993991966456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3343774539637663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29406990191531956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4172398210671924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11634993234874169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.916309435794649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0198845281243393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6204375770959756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20170286668229087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06691546893490252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3751486372141122, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.83131277631729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.004244186957564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19105839960146137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9206367420116695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3401210650931448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.916309435794649, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8650696973181915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6204375770959756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1187927036776386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5070275664668319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1008047349810132, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.730431204033783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.630297470956955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4646774689811523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8292582516458298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7678077045043217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26980109392097873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8366437189919633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8930210845529676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636759593692593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.053475542968608014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6855545968007797, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1343678527002403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4157855173492566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43690626323980053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1031808148706617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04391631824720371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.241029526959017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5713429047220973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142844400114474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4021199802157387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.032879145533010856, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.83131277631729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3657235092999389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21933632007995296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6576991102810759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05748445391185264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2605893507721344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8262152402436764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08265295332783418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.392520527804095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16529623120913853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.2058413641703507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9395952049208061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26571743202404413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.41833599514156333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20170286668229087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09028177764211276, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5070275664668319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33634292267702537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2680952282030833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.084009141813806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7229822059263974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6120828382995717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42854615983300826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3298747678636089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.153567369201875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9400948126472863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36183296935405473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45799707437258463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5204671384609818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8555629932824802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4757410114980005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4630251581356182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3694204563003682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.246948819181107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.695660854715382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0441284738137218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5441641885365402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8769049820367983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005819359424537263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.659069363105247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4776111067337343, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6516261167327215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6289471736491714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1969551360283868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4777458960750143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.874847624795889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005819359424537263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7639154150349077, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06164864694965755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5644319560686644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8563165818668699, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6516261167327215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41374568541208406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.301181397510765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3686188659563352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3694204563003682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.004332117036655481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9470960097777468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5441641885365402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005819359424537263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2448886602447846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5975399673817252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021551820156257784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5182788743738982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4776111067337343, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0366319038189045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7654470333547032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4551959640837258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3637101530857775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3271060576567674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9500400806390125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04339272389337054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8469450353368446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.37890189232966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6374184448415788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21638312289113698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6120828382995717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15392830886161035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6595314134619845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2691533407225057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9248144615424576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9077689283429466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08175391911251784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2680952282030833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.786257445009748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5593189920238022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6120828382995717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42854615983300826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3298747678636089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9880138386234898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9400948126472863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6560823961834525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8955171556348893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9523730776132778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5542740145055167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8696213514083952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2730832345947303, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10000295162166739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20085135003251214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0011694186201878232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29148816425825747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8052095323575452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4961488236040301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5652699801481016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6181713708044972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5516446796467304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0352431120370706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.696555581081132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5528909137667606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.389995721643095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0103766494601127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4961488236040301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5075064821293123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2516907213153954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9102488679455267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6560823961834525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04764421298381577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5744534943683548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4961488236040301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9777224970828078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2691473271774636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06891326384308138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.27183665554034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29148816425825747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9523730776132778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4961488236040301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.454756405950594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5075064821293123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1921576573982167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6560823961834525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46080173616953624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29148816425825747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9523730776132778, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8488050248595855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.360312919034576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4425591436952923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8116321800180962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.88873732720886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.710004947998012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04762257194202868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6999425400699955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.712833786741014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7074002098916842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7534537838859507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.026569131858748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6748038551768307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0489634158330912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.06219201485425549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5977948368900788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4528288630885686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.856483500583787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5761681945529339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7098411378417642, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3381146679650832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21245665896602275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2338250584607857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.675758377623381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8371642946462161, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3128061210340243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6430642166566226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11701097986454145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9995687582624093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39482180728022365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2395428066558196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.060104844672719863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7399577606725325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1154252871260786, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.631231003601294, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.114020294506604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.504121224120473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123002336074746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0220877317224528, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.394672771727321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30735672521313195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5860182026462246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20003913564207226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0129260449464175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.926492104385646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.041288964581324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5963629051353012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8639359579785832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7573290726544066, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0731182792270668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9056398980364064, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.476638666256865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3296207211614296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6800473270097345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6489889969541918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8633429101676904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3747869960922957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23651189279941787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2618043569477073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.719728592437714, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4271850280917897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9040215165076364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7630217235422082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5506520110770352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21591932216254925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7157240910321625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05795669837851915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0391779857752015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5989827936922378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.699456505192795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8532595935324587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.136792098962917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2043015428117248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7226472365131043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5532797528034374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11731667817679226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0468320379267966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.432506467643448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3437783023979057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6401055353995965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7102932478848353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.684866377712201, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6801667275696239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7316313346005152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1415953810237407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8759928969862363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9733854630655403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0667503145292958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0921418007212602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1387699809209546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48609619434089213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7442978848068703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5307727149289311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9801130580308133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9162513089686788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8985753287853744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05447506633189534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1124806691264648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3828544215159855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.257674225219593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7280332862747876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7279444290993082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4779101105036316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3011324370054815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.626289788064217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7174228018165807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5241622543190858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6114519182470777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6299603133682081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8890552706958363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.707103579157318, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4419867916538101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7865799406872913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6407503357378732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27236697386564346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.464651258809964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3280912653533328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7149974955972244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.516762010015063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1173070166312926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0185891960211646, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.262613664564607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5842439534997045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1293859985978236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7025731562248179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7568407904976496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.031042737536851106, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05435425018450757, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7196639172945398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20500081354268773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.38754582268566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1000380255225857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9137736139968915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4096148725647826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16924555640332106, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1072621208910401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7566200787662987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04847074443033557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.25914860307717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.025373767328762495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0003888476601174688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6067508760554491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7119102237637618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9509501406681347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7666688482248912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9820263375097233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4510151987820925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6721355908212372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21355634437362803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0347360432671986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44527921925612546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 14, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9570841510569295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783288004795553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6733134503209327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3688723974039543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: false}
      - {innovation: 9, source: 4, target: 6, weight: 0.49561500273557246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6534422963968854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3904806576124717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1101616908375167, enabled: true}
      - {innovation: 30, source: 3, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 6, weight: 4.559599871560738, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28336314558572023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.639558186905248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4605471769452594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.045493150730649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9351404565132708, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.584517838469665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.079136232273655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.899344817511097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6539410965375577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.785330865860207, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.069239465920034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4457908326481306, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.336381271719037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2600732724585156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.015911883881885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6294287244469197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2932675444570772, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
species:
  - id: 1
    best_fitness: 10
    last_improved: 17
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2439167277053898, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5006794582753114, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5839795236523035, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9435402432174333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.31336201403296204, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4832115952260136, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7433339504781633, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9103780092615181, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6170383093878234, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0878506272135844, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6213893699509636, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9837129645504485, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.11303061977960871, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3311942103828114, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.013786761703196704, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.823867836144137, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.011318182291019697, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.037171801935506, enabled: true}
  - id: 100
    best_fitness: 10
    last_improved: 91
    created: 84
    members: [9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1950178570210446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.011100963775222, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7759832551341034, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7085679312498019, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1935235585374002, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.084265247218905, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.05811135827432401, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1597288700884216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9673274634998407, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.44185560114162564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9614174663986257, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6760499564923714, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7978252335961906, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2972797243591091, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.1917805879938026, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3371307399577974, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9122153480910173, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4465884925626232, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6591090313696719, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2030594740273046, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 96
    created: 86
    members: [9922, 9923, 9924, 9925, 9926, 9927, 9928, 9966, 9967, 9968, 9969, 9971]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4293571237937691, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5835190047608416, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6809452249630434, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7745473954993927, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.283057872900667, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.004020205702097435, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8089010834743566, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2197298188532713, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 5.67664953382549, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.5075064821293123, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3271146382116943, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9301877175555733, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2329866558107003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0104598279098491, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6619058346815481, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3228320978166017, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5156945657713564, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.608040190213543, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.702780637970738, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 94
    created: 88
    members: [9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1000743444071905, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5122099677745346, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8238912213879817, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3564598767960097, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1363458527484285, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9602590136583, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3651917731432084, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.007977674347746877, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.212368372352314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2996488492646616, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1445201487774623, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3596848248706572, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3086094665875583, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7938586191817557, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9126751520076726, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.19061682725264373, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4867778065069443, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5397710961075266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.48572447383183326, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.259582803923495, enabled: true}
  - id: 106
    best_fitness: 9.68779925972655
    last_improved: 98
    created: 88
    members: [9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9981, 9992]
    representative:
      id: 9855
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0407320711323862, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2332620247998394, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.383189011798005, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9292962980434945, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7139771755740225, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.9666866445286515, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5276824991176825, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7138230476337095, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.117064020362821, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9783594950584968, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5033916999725006, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7779150399801649, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6654873293777005, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6762675363823982, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5118441122889243, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.43638398922942273, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3830529037222503, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 96
    created: 89
    members: [9951, 9952, 9953, 9954, 9955, 9956, 9957]
    representative:
      id: 9864
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.83131277631729, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30609839532932814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.01565991007890835, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8527731601678626, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.29711393662111674, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.950643134601711, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6933467677768036, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5526138910311089, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.05440011518388188, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.029087317985746, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2221634884458905, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.612421346696765, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.916309435794649, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.12422492661268547, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5072556308501662, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8207714046911717, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7220462028812519, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8495197552747072, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.027887702023229266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6422781787599057, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 94
    created: 90
    members: [9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965]
    representative:
      id: 9878
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7395844512698857, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.36897590242799283, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3479995555351567, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.10294422934757441, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.493567798145323, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9563647981964524, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3997172961941198, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19219252781467835, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3921745117221709, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18089153043862816, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6272006674653083, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8992791810067549, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0326091588474446, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.5400633978711395, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10681695253670281, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.46960343096986445, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6506987978797639, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9852185883446426, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.767938475280981, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8045076669419093, enabled: true}
  - id: 119
    best_fitness: 5.501869281010298
    last_improved: 94
    created: 94
    members: [9970]
    representative:
      id: 9896
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.001229286103096472, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6560823961834525, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8626418218644183, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.29148816425825747, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.41355793778480154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9523730776132778, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.49901407411915755, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4961488236040301, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.992063393151153, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.5075064821293123, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1328909437905978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.319828520476122, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.019910045069202992, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1211494730074278, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8879886841885349, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6251931577399352, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09304932902634938, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1670792477721131, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.0201277586566031, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.748960641089293, enabled: true}
  - id: 122
    best_fitness: 9.603913822222607
    last_improved: 98
    created: 98
    members: [9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9847
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4478669120081222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.816599888800083, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6995142916629495, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.029008679939652775, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.772199786858069, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1559955474285022, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0976444109197852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.3708242519361185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.559599871560738, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3410160417719241, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0146508436110246, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41385480231322125, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.818823138596045, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.04252424718029879, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5288274032008163, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.746840614762993, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.657329379164195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7258646312955506, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06982966284643992, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9994928763022344, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 654
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4147680901259658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3447461652999853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.050482703916132354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5576389796626096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08855092017625221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053295794806745844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9096978528514691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7365700355659278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33344074698861687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1491368291673867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2346817855838963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5477357693978975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5995965872260796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7721318456917334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.005324287159445329, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36339673299688435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9051008774475311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028925777928505425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5670989357986549, enabled: true}
history:
  - [0, 3.6759455809098096, 0.09126270889223688, 0.444378611801968, 0, 58, 4, 6, 20, 0]
  - [1, 3.6759455809098096, 0.1448347049527564, 0.5829024706985854, 0, 100, 4, 6, 20, 0]
  - [2, 6.777029166345504, 0.37193700892324516, 1.0945085893757374, 0, 204, 4, 6, 20.01, 0.01]
  - [3, 8.375803246125079, 0.950853975163625, 1.9235882330485734, 0, 392, 5, 6, 20, 0]
  - [4, 8.401567323401839, 1.3446477065816194, 2.19175413021715, 0, 467, 4, 6, 20, 0]
  - [5, 9.663333939289489, 2.0624013534376986, 2.751955600000645, 0, 518, 6, 6, 20, 0]
  - [6, 10, 1.6287689126759646, 2.410996111589317, 0, 654, 6, 6, 20, 0]
  - [7, 10, 1.9329775517352532, 2.8250266449360284, 0, 743, 6, 6, 20, 0]
  - [8, 10, 1.8082997729633619, 2.6656431026477483, 0, 850, 4, 6, 20, 0]
  - [9, 10, 2.1870493911776654, 3.01362637152333, 0, 900, 5, 6, 20, 0]
  - [10, 10, 2.263599992912222, 2.771067631890426, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 2.4936334088752456, 3.2592236332641855, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 2.483702773205505, 3.1525143125165056, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.481603976180394, 3.1628199084791118, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.8094353815453013, 2.8068742864175973, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 2.5407217500916905, 3.3138211292626196, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 3.08636715369424, 3.4367258007796315, 0, 1600, 10, 6, 20.01, 0.01]
  - [17, 10, 3.2718983003891844, 3.515526887819588, 0, 1700, 12, 6, 20, 0]
  - [18, 10, 3.3817222304541747, 3.355426901384607, 0, 1800, 13, 6, 20, 0]
  - [19, 10, 2.949793335370554, 3.3391005920405346, 0, 1900, 13, 6, 20, 0]
  - [20, 10, 2.9450534573187923, 3.4021491206050314, 0, 2006, 14, 6, 20, 0]
  - [21, 10, 2.940928481063241, 3.3052444738843887, 0, 2100, 15, 6, 20, 0]
  - [22, 10, 3.012765830527547, 3.1904662003275455, 0, 2204, 14, 6, 20, 0]
  - [23, 10, 3.13462065123215, 3.3469845819401876, 0, 2300, 13, 6, 20, 0]
  - [24, 10, 3.6878520728126767, 3.7290471432214045, 0, 2406, 11, 6, 20, 0]
  - [25, 10, 3.0126991897173325, 3.3675216419437364, 0, 2500, 10, 6, 20, 0]
  - [26, 10, 2.9362757300530182, 3.455686004927893, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 2.856395245945058, 3.1976234448564673, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.978137788343442, 3.528683502052759, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 3.085982267763204, 3.7848097375018113, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 2.5341313381049617, 3.4485493074774496, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.5548357367079757, 3.5392056293131655, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 3.107087208309293, 3.606096452038545, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 3.2741634107861173, 3.6174753414206187, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 3.3199236917951804, 3.7485471537018036, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.7531085734059273, 3.3184527387787788, 0, 3500, 11, 6, 20, 0]
  - [36, 10, 2.959992002308026, 3.7001853255249286, 0, 3600, 12, 6, 20, 0]
  - [37, 10, 2.7432626347249, 3.586102989565567, 0, 3700, 12, 6, 20, 0]
  - [38, 10, 3.2394877586354545, 3.7084682797492987, 0, 3800, 13, 6, 20, 0]
  - [39, 10, 3.992870986523211, 3.966735641021144, 0, 3900, 11, 6, 20.01, 0.01]
  - [40, 10, 2.991876993359661, 3.581070073829323, 0, 4000, 11, 6, 20, 0]
  - [41, 10, 3.2751489608588695, 3.8243947664671674, 0, 4100, 12, 6, 20, 0]
  - [42, 10, 3.6682027693351302, 3.7124735566235114, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.9242074744131603, 3.5629161308671717, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.9869637443150343, 3.4250559149350197, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.9492492938586947, 3.587090602510581, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 3.3972158747324084, 3.6465253965064175, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 3.9530151176582033, 3.8982482261003817, 0, 4700, 11, 6, 20, 0]
  - [48, 10, 3.428347555365782, 3.9154642157568507, 0, 4800, 12, 6, 20, 0]
  - [49, 10, 3.346837059213334, 3.715317043295843, 0, 4900, 13, 6, 20, 0]
  - [50, 10, 3.352099924710331, 3.5098598444587368, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 3.398611658329983, 3.575125336592851, 0, 5100, 12, 6, 20, 0]
  - [52, 10, 3.3164777057500703, 3.622992356795229, 0, 5200, 12, 6, 20, 0]
  - [53, 10, 2.7613002270078817, 3.4839666343045854, 0, 5300, 14, 6, 20, 0]
  - [54, 10, 3.9057041386591953, 3.7261860278387458, 0, 5400, 13, 6, 20, 0]
  - [55, 10, 3.6434177681492383, 3.850066862339619, 0, 5504, 10, 6, 20, 0]
  - [56, 10, 3.065454985737324, 3.6822143967719287, 0, 5600, 12, 6, 20, 0]
  - [57, 10, 3.0699924441197117, 3.6629845842562565, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 3.1753857183286844, 3.587063382774574, 0, 5800, 12, 6, 20, 0]
  - [59, 10, 2.9972280944435954, 3.5067116265588303, 0, 5900, 11, 6, 20, 0]
  - [60, 10, 3.296869498841316, 3.5712313863848486, 0, 6000, 14, 6, 20, 0]
  - [61, 10, 3.337472936756647, 3.450555956400888, 0, 6100, 10, 6, 20, 0]
  - [62, 10, 3.0073845342908125, 3.497366721085926, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 3.196004738894574, 3.5210173967600507, 0, 6300, 6, 6, 20.01, 0.01]
  - [64, 10, 3.1613262893742853, 3.6035625669366067, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.856321799150038, 3.2302366392540547, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 2.661082707093751, 3.5313553229377734, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 3.3763645531934996, 3.5038625571635578, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 3.368583181718788, 3.703709654137, 0, 6809, 9, 6, 20, 0]
  - [69, 10, 3.138368874535964, 3.5355920413460313, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 3.2007333294370013, 3.6215723592782068, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.31205733267433, 3.645825150392846, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 3.298002704294577, 3.7841010870122584, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 3.993380328317359, 3.6938184351733243, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 3.4923455569505197, 3.701379461995346, 0, 7400, 9, 6, 20.01, 0.01]
  - [75, 10, 3.244829297679014, 3.7207302449800874, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 3.352533203890406, 3.6910204039349317, 0, 7600, 10, 6, 20, 0]
  - [77, 10, 2.708083751894516, 3.307219189374539, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.357369974147626, 3.542109238451957, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 3.0358373068303224, 3.607601909751598, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.8811163751063633, 3.539268850099219, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.6881825398656702, 3.3239376085083743, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 2.6147789021312438, 3.21172355779211, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 3.070955672252045, 3.3353718428091064, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 2.9229889504195006, 3.505438993722517, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 2.94099523046706, 3.271867237884774, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 2.4304819028031694, 2.9287636697905186, 0, 8600, 9, 6, 20.01, 0.01]
  - [87, 10, 2.1829249817214946, 2.7131696564809755, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.4052330136339846, 3.006370797981664, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.270574598117868, 2.9029022003929703, 0, 8900, 14, 6, 20, 0]
  - [90, 10, 2.92279011686178, 3.1163549797673227, 0, 9000, 14, 6, 20, 0]
  - [91, 10, 3.318236487570575, 3.3926774355467892, 0, 9100, 14, 6, 20, 0]
  - [92, 10, 2.4431809882047886, 2.76146753188812, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 2.8710514761038137, 3.1580276998615546, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 3.1774788426811678, 3.32919761038391, 0, 9400, 13, 6, 20, 0]
  - [95, 10, 2.528205427815572, 3.1992371695397033, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 3.200614830946596, 3.4093504093742935, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 3.3167879081729983, 3.4163438755218136, 0, 9700, 9, 6, 20.01, 0.01]
  - [98, 10, 3.193363672370658, 3.33833820696601, 0, 9800, 9, 6, 20, 0]
# checksum fnv1a64 78f7b72112b33570
