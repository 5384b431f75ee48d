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

rng: 3524772536789487784 4011786109607691948 4308380095719763833 16403616272817879815 1133662723671566932 9152133452758059148 11301307363205053208 4073358487559308440 2519950005732107571 16006594369742544189 9517217763852416239 7244439801998774507 14643792787360856528 6596116112232242947 12230968535282484268 15597174793848165654 8277901769458094048 5186775931768787998 3303101858043427897 5265004175746219782 3951584497130209358 10632898934970912042 10522023111556899494 3575374816377767371 161622179779455559 18394455811890345735 401409727256812081 10132769100114699920 1895680117407239762 1200976174489622541 15446918799682832239 13143553252246611920 7555625855609406500 14146324985189162686 15416937458169570310 16274529436931026839 11374625498927451143 2087253122808781636 9027369558080773092 12296267591576054414 6288529819852099536 8564138234519834866 2489388719048661837 8900062191446417311 11668462206250830418 8637736279817185699 13498132347182826942 6081777321991953268 14992524083859214233 2937771349077001327 292071215321508708 8559547666086212086 8485429347918157318 14059830315391507717 15779635091479162124 8368585977840255984 14499156060371489590 15538842767468842204 14653201355900191548 10019388499488741834 11245158632280796120 2535228644788693132 12350523638782920092 3015444665780838161 15143602780135173252 14792307361794580436 16323207241788248722 1882718495129328593 2375709125480812468 10348413741498243642 2791113349437647355 12853355528259508199 16915334262130491056 11297176950197308076 15712569832520829668 7842354562652290253 2274966324210548678 17494405947643086493 1297575215274828600 4415331175743926001 4324174526559000029 5791081103081225521 16136563236497368493 12549984492163497423 2717597140122663029 11724232992785150888 5506623859952165537 11066269311251262045 5384854221793339012 1743371383355684121 17133333534930881357 17469571369637548984 574468523395437708 5571657702010190944 2097970659821451687 2123089600851473028 6955508345697418512 5554236390254450104 936925486056320499 17543322213680518832 12040858773043750292 14176269886297494428 1151607790178095925 9049016842162894078 17683662274968408077 11857534254544530103 3067386653923724767 4906628320063401406 15276887374738743079 18333596723598484792 15419424115072552110 5595489651914649420 17007696115004678821 18115072780374432011 2145439607186242135 8158501932010741978 8774286476399103176 14974316737194456225 8864938861233354311 2379497595083502046 14848346621531814600 13302816716918954220 8561691719117824403 10605480985371317813 15517855876807555138 8772864130145115867 18281058139932554426 1084891030760590558 12531707793442312145 11119357444685088013 281225908464664477 10645637237345427036 9283965130074246117 5353699073696932826 9575876911577091080 6891442550341324596 10341305131582735440 4621994522321798191 16209265841179695266 9359484304170484606 3380543275328298274 10466477211898544754 359118136569089011 15210982624366209411 10512480606164115654 13625669538795631779 14203592830392992041 5074312580878461337 18226900368257785550 13360732451586916275 6605982706799835693 10738227235147140985 8533526508739090241 15957824742926872558 15828298576545058242 9245864161122204915 361987430224142655 3967800909049016534 4310841423372736813 16500446299754262838 18446279224950803805 260263277693021681 14679445874186188545 12388779335459926586 12902449608373210844 5572486877387731798 3150249700439334264 17361747298896519499 1901648525882179029 12005279835396502669 10395368241286124539 14764590364695593058 13787826877165099730 13782740233455348386 6143891951652833858 16889822880244168534 6895526616958647031 15667216535840793017 16044975102067458487 11549243951549979028 11616983888140976356 12034985836049371503 5540810026153635256 17413719846950863098 7900007732068859411 9988705251566388908 7632418351824494002 15127022566582925655 6639127437502492633 15687791675942699298 7651399922212188673 2855814067142264138 14595554340883223752 3438797063862975673 12577586936013413030 2447407016021751636 1656383365987859542 2464948295756229846 6374748538332844699 12458208381502561989 8251459708338090643 6294475346211197665 7244922551862502808 6156093012047277571 1460614670975620998 987251765812725026 5229368021389609637 9059351588462863498 17283849017697471522 6292202637224692843 13008984703253095768 436537098343844640 8486147285602810598 12144620483280915778 4920072316406910629 6839411906319018275 13720927127256495271 16553242685526654386 14665130249170114734 18189095608221781820 777505902301675896 11914355005632694120 12403704378316978633 18129528196529622801 17399593629937958684 18079689961465177098 16741188243386522740 10175928322546668048 4649489769090661161 16267550096514434919 3837459144057675728 17358990857775933998 5795382437868400204 5080089693905013542 2698689922301357769 42591557042647475 7895573738667621415 4429533441765274643 15549758376498743220 12676472233978392234 1793120088982634018 16839875547468769908 815914142686451825 10595893300335869183 4173240350993939353 13470000013328353031 2313459478672713111 14769360772662894253 13493800653041756024 8267199066649102080 2504532126909656125 13322573292984078871 2136467005976624855 10923671791033804679 14979912404917663695 13203598764862609605 11409852024392755154 5077454711074955173 3957721401492820858 4002420924006428103 7032967808820271048 10190207896992868773 5601600451772289293 8868103742013403564 2984599722168687891 210237663496820742 5605335873967654639 14636164314933035492 4680458121275016802 18409334554858044881 7401740572415481588 16847279084069318666 8049987990416234441 230775854319546894 15933678288671391211 3446586084943141656 11794575955935831041 13235464969264324283 17028249662496503674 4466847604685683352 13757405576552081985 8155005981103889217 4842950446816463032 12144364914237595149 18147000314742431645 13527389737577830230 7863569299079062947 6405028881796657159 15516082676021929396 554312453466037656 13826772915041394667 11914963992568790496 6503875336462906937 16312850879628338954 14599368585910127571 8821612754389493315 266906309029868218 15968298757049777025 7359620785897534980 14444900981183112332 17342241749530395052 13614550140817001852 12622620545403878959 1813090539900976762 9032912469191910332 7187731396606756353 14032656230795381527 9145514393794002596 65073240394423620 12033633371840302291 14784619330616242393 17168276456200328359 183
next_genome_id: 10000
next_species_id: 124
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27], [13, 6, 29]]
  splits: [[0, 7, 11], [1, 6, 10], [1, 7, 9], [3, 6, 13], [3, 7, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7177560816924969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.051457559656406415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3150012637698161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42077308760991805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.01485004449327243, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6737408989431249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14056484907831862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4272725132070464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2869430779901223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5043117734432054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3451543618135323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48871788659257953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5645686568712562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05361562528875441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.655989001007202, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3432984987729908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24796586100839357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9220314738506042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6830274703239196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421185046684284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3875539610153664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27312625367152327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7320348603641078, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6764552644890309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7500338316886412, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9328034555627911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1375254387358909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9960908185214412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.448238471618695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.998916854716207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20548250656177652, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.42471111541744183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3807984650010283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5236296336009684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.400792722513061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6225447980052974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06481113564887218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7071704299409256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8745829869915682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0937448150186313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03982857613847673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37921705700226305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31303458424190805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5565547707071232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0914881904291518, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0256374989633672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.023434078595949204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5026682641620471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.534033085820201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7278595455952916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5029082769328971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0083240898184211, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04826982959325858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2467292247871886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.055719796878878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3916309158967872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3896693953942985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.174665790302388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1531719880693816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0310384606041798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45934238226723695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21354494695470838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7041573918502035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0256374989633672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3769644029349557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18461628327897617, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7300206057327715, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9167375307982655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1134568324906176, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1294349280656535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3432984987729908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25231187544117595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9358660811337705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421185046684284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8332492743296908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6691327222267835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9259532639827648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35317286387809893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421185046684284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7123097355435648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0026869379821282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38520906226612717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157639188032706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9016376470827535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1449804204299272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33117455994791506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.64696504513477, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7536426696463924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10257290911247859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0261179027251788, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5259501099088277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.230875427146513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35990776275019043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1088207921713762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3320629677071536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0256374989633672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03422194520148131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49984492171515893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6577028200832855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7961202819079543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6831918383905813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6738813771124821, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8017592475918793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9200364698638526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9717455005170058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24567485826959237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9799966319073303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3303281233026292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3776725906584869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10093808754061717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5567946869533646, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16558966201510267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3637537889754365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31226135754961715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9951866650633491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6960766220581047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.712625709012891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6081975591676083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.403655049335038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4110906982753393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19350674474458296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5216249062186227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3226945818854226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1405793161440814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5384444231030705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.645093478037162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.062108215784620446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.097007444143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.516690509432904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3095344689127655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6042979522255949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06801303003981352, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0663747970101105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6787106461978725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5559989677386532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5579823734666925, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2359972405904043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8909817504768266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.444377159701613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6807696946113198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8482251205210869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4533693074701991, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6014531605119948, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.146647606152451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5602826391986802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07772645891351128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4911099799109686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8546072045762616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07875971327599623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8265929829718033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5206230804920795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5067867041944671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4830262257269806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5050453187049668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35444253829018896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4009160670700096, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6926495904055155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7421185046684284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2631708085058806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.242890401741988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12467059390273458, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.469403194428853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08337860649584539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4072479350047818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2902913397488833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13505426501831552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23231973289346486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0795040418321593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08765026740642334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3476624201787749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5526107743289306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2268906827091482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3395020186993196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39611268811698364, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.390183028410331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.047349361272399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12422684445228382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5560980434247038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18473862989923417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19701664166046773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3486500797528681, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0315972184518596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04652582443978054, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5939305385545288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15796909417734828, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9519527540328636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9409354422716124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.294972201669522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.589417933645226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1837437275374717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6607923756522045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9004067316915878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.173722044809954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8748987287612982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.999646133967155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19755979459974093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.404079915725649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6781357291256151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.048968222393817706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6762887582708443, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6191821966211546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8220061798059001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8115139300635288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0212555253296003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2684280531841006, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.341697528544977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06031772791100315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4145591793204195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506064393598094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9602071758954156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6716948855558509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2431473232666227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.39977599533899155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6050995014078329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3381765402960106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391567876813128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7323410284427411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4650484783742328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8105473342769662, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7161077491499818, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.341697528544977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506064393598094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4394548371074944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6698615480138959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4562150215936385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02178818205236077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09223277548006875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3636536703671114, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.707345793945626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3597892169134447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9565866962893304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9734605001301275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9042838064199563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1669963886508414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.294972201669522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24927780122389853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8756761002662574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0880492929022887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.675973861353837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9125024012047651, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7597086309320502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.64541556480471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0768567129466968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3906593340647984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3494421655453215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7799182877338634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5432248415944674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.597224401474473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0368700937652013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17943589133585092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2683566498865855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15796909417734828, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09049513132596854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0198667494693563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05151388858585659, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2475135795990764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15371234074518642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.983952023329109, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.341697528544977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.158007985176443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.092031177427976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.990352055506836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0335536402111598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1343284764232893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7506027834924188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9565866962893304, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36996202948723833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7512778538981739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.594472553329136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37015435822354614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.765014419683414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4115060500300363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4145591793204195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391567876813128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.181671148700294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2841095139525738, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5975051547322291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.342348953739854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9604264329706644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5203272551330814, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4929438115028013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4311781837476674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6238293135465438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25207095441492106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.540825097025248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9816711781348546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.341697528544977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4134308101487108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4145591793204195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0391567876813128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0029952661681347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6716948855558509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41411061699720536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5975051547322291, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1200455432234488, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7653842090978581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4134308101487108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.306929604241272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.142976510627565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.506064393598094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687848084556753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.515614796462117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7390052910585355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7660792559321529, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.506235560239327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23768439253181617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13517707629811526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5406733424626433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6821675073149445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.890123821849288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2939283250565139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7161077491499818, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7442348333032665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5083381792550665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1716668028146036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2742858023681982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8546034588553845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.5455946890591825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8074502280466772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4385924226168137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.04498747391488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6722894018874762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6878874517277471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14555656635152708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.439591952092657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6854515577595837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.011612536173355559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9291534515590024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23162934863557744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7597086309320502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.687547787734865, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562817965074885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6015051685942323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2701542480692423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.719672339369109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1947623635329443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5711833864786486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8936843813704882, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0958638780292156, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.981289259284322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4825033618107475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8270095947079037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6611266754850155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9409023613974146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.930662430835082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9547173045705264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.515392810923412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7575437482740184, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9442830274695644, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7290455540043668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49625585913829967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.62286199271373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6175029012558164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44903291468985235, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.341697528544977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3225237217225119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1669963886508414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0029952661681347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3406131825730977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27177581848881327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8756761002662574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31250957423897424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6716948855558509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8554107004320738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5504679061924143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.165576048403914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7777804753121247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.342348953739854, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2330072372729593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.687547787734865, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7344957194446334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7745146535506477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5120195112140388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11393228228902941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14708546716868892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5929439857264895, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4770279432397987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.061915980063544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.908513648264593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5372264155887208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5184129562871661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.785985711245547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7926008172028904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8741941991169406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3179322218865057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6393712149154397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.202751628324058, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4242017662938312, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2617539409117019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.015789153097685193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09645714749164452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1008331047716564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.594672238927118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.326951890987834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0196247086348682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8336745599039448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19430119282121816, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8176710692564162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0160088411417518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4719210093654256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9155142740125801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9154563834574834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.760627430799624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5945969137538083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2438587321910543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0054761568221426, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.136527607540864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2901983195324818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9500546650662858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8072379316224069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8380834476022303, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.266257181334971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9679570678001141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22549584251231714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5097404104609322, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.412463730594507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.303156281149048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1431059621004394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4215076823813837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.476775692242856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4453864255329063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4592354767305778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.783568109939943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4253399832121276, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3578192127202642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0329943083899185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9671216313263229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3349978214455915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11499294662222959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.639419644976878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9243357786380513, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5176164329181216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6652447058241093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8014095400864281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.052449574016411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2755586406805627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46027310974862384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.4243724124258272, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9085583767103134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.305268098289123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9672566465011874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5978873405698435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2620798856143776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.120965416654083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.142354397777362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3705295887452716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7300301216581969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.48476409826204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.224625417774008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0802346865691796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1405821222848678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9048948060020185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3137123307683312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8112772257344469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3136921776791002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0640938915327829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6730147390990521, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6339373656832743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4874366603984424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.221140061913607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5986401458444317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8928032549514785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.625477718275629, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1419403499559975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6932434676689545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8813221506106013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5151685752212884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37386940658971, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7563946629302988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16843527113371087, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9623786437864212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1976911438250686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9220913839583232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.55161356457166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5006141010435787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563440517690763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1649881704706164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8761069063726459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8294309616722383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.146736709291975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6025983340816747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4450487878268068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2545666333993304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7613405536226505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0546777858437624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6332584396711729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7657773610926739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.556763402525172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175572912073358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6510798709092869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3447852969139504, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.815744932521118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8035560266441082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3307244879538442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652757780808439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2121357798968175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.777564243293539, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4465124158606544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12402236832875846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942545742505702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4338900792832021, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.772352906609707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0263490679149223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7206712283298815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49911040962132236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7659966276661547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34713419549568525, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4354683987324255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6820217794157375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.215833700249936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2815239704540407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5033328316724226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.138789235979294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.219219362937439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.396453432803356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6174795063868124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7800566459880872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16598753548513928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4320348924918953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3195588042297879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9295902188802552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.077942209475933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3587548829054144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5545729040742562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9324218771454026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8856419773862576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8095076276395118, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0755317791995197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.070579689073604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5857189064873984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3386911475451907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8149413851504179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6409879951188558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.576238470440042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.822870366865772, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47088010242500256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33659107333820965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6820217794157375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.215833700249936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1928363883098125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3803266131190093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.138789235979294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.219219362937439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5826563961185394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.492968783304673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13053881102391196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5679549675449813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47088010242500256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24712385361034062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.215833700249936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3962614520759582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4093507549889668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3803266131190093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5447819453223097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1760931248724704, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3257675229314927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899521920083736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0279115857727839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1029735582981397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9193196532211356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5341735880480502, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9352234770630663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2488543113704602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0479634833711726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.82368157014543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37016879900957433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899521920083736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3588881863481463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7381064327447366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9008584309345449, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5660432095708328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6207123824448634, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829462718451436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7139138923972814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7381064327447366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6052454793358253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.819613047538063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5003455291591585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5660432095708328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3389607012186409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17691856935353273, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0457005081972184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34270586262314384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6493136026898918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.466962078570863, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1287864900427664, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47088010242500256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8100662334215137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6439471695857208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0036861785709565442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.981895593796638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3803266131190093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.654495814442458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1576333772624676, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6559099151714757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13053881102391196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.738617646657864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.018308147498242278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028168297694274702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7510492870115782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4169714448454005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9057712544325922, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6604090699641305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8856419773862576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6474238148255465, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28450896089019995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18700160247523212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0367190085476032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7745409368980836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.156919700827483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.812820032155809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1864006439023005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7235683961666144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5182508634664631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2336200414570721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5945247102853837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8835820802423568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6021973760335877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2815239704540407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1349833358405217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071752954047632, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5102892028615976, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2776024945929068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8051556533411697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.925989704412088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32434725679521115, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07274270827707219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909175555746407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4574676571042653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4207881129057542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3928024704542383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5862229588720549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6583117382164252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48440431949280593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2821651805969362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9185294880891637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8221357388020893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.96455828874167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7539305338510103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3461718700692216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2465414881140543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909175555746407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6068952301961816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4207881129057542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7977348953644012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1659652792810884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5862229588720549, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.046194024278607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16584476859308972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.486474713479028, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2465414881140543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.909175555746407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6068952301961816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.360483198706518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4207881129057542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.922728704060013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0679429776980633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.374531092089912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8124458563043901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19983840882613135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8742173055339028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1730099571574524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6575955398579132, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3609490526010426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3195588042297879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228869536912198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7732828098699727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7531632858485813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29635579198806666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3834393175363822, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17998412558869975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33659107333820965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.215833700249936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2536470771562922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6263418327158461, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0861722045272588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.138789235979294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5980362186215444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41223857524516516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.554014586408012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1717241081786538, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6600448524496401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.546700313276551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829462718451436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0370616239377077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5437960302166487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.060283596543165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1072395191049869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.213019580853464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.729505228803903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3297320765543841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18735530503573172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08892055097000923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.269100162707075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3025604493054511, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2465414881140543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.016364442007035462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5446189600321045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.533233842230763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2655658440575872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6321238071196114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8284760534522717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5904822910536718, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4294297446686524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9778206330313122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04852018115288992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6848828221703668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6510520236255282, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37016879900957433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899521920083736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829462718451436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6523566882102735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7381064327447366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7594860865865664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23824697500926117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4260982500150083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5660432095708328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4796719720948921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899521920083736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6448836394323205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.96455828874167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8886410289892723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7381064327447366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5996064530154535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30483244317550817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14729381791058785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1448511233407432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8856419773862576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5588849311239636, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7035576685754265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8873452783784546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3408381273115901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44213302500015206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8233534374064287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32465293151080865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.19790206346637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3774613400703748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18187345554612544, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37016879900957433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.169619790262507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9392658089661995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48314687114139204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0579929480922887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3485097054580404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678228340396035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9635955413112726, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9014000320812738, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16584476859308972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2901195289982983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5942598878456923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.494140232523168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.47178861067632016, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37016879900957433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8899521920083736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.135649703176837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7388193980036077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.346836918805528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29758396014006283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7588735876440045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.033512699868025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7381064327447366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47752102382413586, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2593352924880596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23948267872273035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5349692276991594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31640626658906557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.133040977307615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5654655024791244, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5660432095708328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17994971089531742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4661863363124116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3255480898026244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2815239704540407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3195588042297879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.96455828874167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8836117422784597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044480047350865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7295754910413608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0037557613032895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34867177864195553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.611079676876422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9097745315208934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13035905527374703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7074445434610857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8095076276395118, enabled: true}
species:
  - id: 12
    best_fitness: 10
    last_improved: 40
    created: 11
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9974]
    representative:
      id: 9827
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.48083037554056085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.40296024015833, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5925009963253928, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6146327437936883, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2402749644299096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3605408654112716, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4124966419147842, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.02530465973020085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12279452559491687, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.821351703779687, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6234045478071124, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2607896889500124, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.07841120642326416, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7207425532039873, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6266492740508688, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6112294729657107, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9483228225752747, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1861516668829395, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.04737713279825867, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4877960280772681, enabled: true}
  - id: 89
    best_fitness: 10
    last_improved: 92
    created: 76
    members: [9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9954]
    representative:
      id: 9844
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13399476837387414, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9535414477897264, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.085756811985003, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0390311447258442, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.19988871753928, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1547324531695473, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7832551485326695, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.19307063928865303, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6716948855558509, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8882507185252924, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.31712186045876656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9580360762803288, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5067984546624675, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6332498970646179, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7800113811913592, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0381910950867816, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9565866962893304, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6819400678424312, enabled: true}
  - id: 116
    best_fitness: 4.811564623775977
    last_improved: 97
    created: 93
    members: [9948, 9949, 9950, 9951, 9952, 9953, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967]
    representative:
      id: 9877
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.271680551473045, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4016583094004854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4057985679710608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8897685965394455, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0983744275980079, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4989741753333664, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4538850301573674, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2050819883245865, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8457579502899273, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7320967395693138, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.42854528456562185, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8398199624068627, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.23250434155921773, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5682440728025897, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.3220385603273335, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6818895108522753, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8891902183045435, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.9305840632717253, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7849350551731822, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.27002207324222555, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 97
    created: 94
    members: [9968, 9969, 9970, 9971, 9972, 9973, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9832
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08122896162296389, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.654830053188693, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.072541245743692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9362142280347543, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.9930569535923504, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8702756781603949, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2680961487995712, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.5045649701924075, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3953548922863954, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0351822472832712, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.27988225578473014, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6250415462576855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3526306085706863, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.255108887519223, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.34465609550418164, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8910447789392067, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3185431277158524, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.591726858610995, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.07645722617916073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3993126954039363, enabled: true}
champion:
  fitness: 10
  generation: 12
  genome:
    id: 1221
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32165349625357825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8583091433433758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9574863606353081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5032367419280916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6114797596234081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043725480788239, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2949327209601323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.067894721416036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03788251829947192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1110758358897899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08470025168121453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17794401944799484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.330676455139469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44648387255774213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8058136332788438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11211366467886934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11089998539505197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8025833310942322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3882041228850037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2993059058768432, enabled: true}
history:
  - [0, 0.5683079051117743, 0.00586868635003688, 0.05653656370977269, 0, 10, 4, 6, 20, 0]
  - [1, 0.9207305155061432, 0.07994366412584694, 0.21239536847359688, 0, 196, 3, 6, 20, 0]
  - [2, 8.000000931143143, 0.2607937555889844, 0.9591174375263425, 0, 201, 1, 6, 20, 0]
  - [3, 8.000000931143143, 0.23842797976233, 0.9301795206392008, 0, 300, 1, 6, 20, 0]
  - [4, 8.678310529941285, 0.5115456206466861, 1.5596139726263658, 0, 405, 1, 6, 20, 0]
  - [5, 8.678310529941285, 0.5131980329176107, 1.467280870359026, 0, 500, 3, 6, 20, 0]
  - [6, 8.678310529941285, 0.7774694746256707, 1.6520596129027814, 0, 600, 3, 6, 20, 0]
  - [7, 8.678310529941285, 0.7363751481728293, 1.6414768824917745, 0, 700, 4, 6, 20, 0]
  - [8, 8.678310529941285, 1.1750871220404293, 2.2967641067451834, 0, 800, 2, 6, 20, 0]
  - [9, 8.678310529941285, 1.2104598545444896, 1.9886730420034608, 0, 900, 2, 6, 20, 0]
  - [10, 8.862499430897762, 1.539810072512064, 2.35328665268791, 0, 1088, 4, 6, 20, 0]
  - [11, 8.862499430897762, 1.3436453158025434, 2.2404257565057497, 0, 1140, 4, 6, 20, 0]
  - [12, 10, 2.095546821486201, 2.7407420495068706, 0, 1221, 7, 6, 20, 0]
  - [13, 10, 2.2114854988837562, 3.2941438945650705, 0, 1304, 8, 6, 20, 0]
  - [14, 10, 1.8920536862950612, 2.861128970947362, 0, 1417, 7, 6, 20, 0]
  - [15, 10, 2.2127958336501026, 3.1472754368041436, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 2.1078273643340015, 2.9732137984541276, 0, 1600, 7, 6, 20.01, 0.01]
  - [17, 10, 1.6051284849872556, 2.7571285769637854, 0, 1700, 6, 6, 20, 0]
  - [18, 10, 2.1254429300511735, 2.9202834751563005, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 2.0714381050098147, 2.973330074018537, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.9357503974049646, 2.8896487737511682, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.6415236052462612, 2.5724114213775473, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.7160823222568726, 2.7846647525419335, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.7589738859937518, 2.7660556927994393, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.142687426048579, 2.850975456020125, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.8047834288793856, 2.7217406080632047, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 2.1241307713173, 3.0329527823167144, 0, 2624, 7, 6, 20, 0]
  - [27, 10, 2.3402620878161984, 3.0011660038281933, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.197911865881649, 3.059960167607302, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.2142539796047744, 3.2101833655189194, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.4238985903108352, 2.24953138722642, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.4296461494947017, 2.325968584494203, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.9507574281467859, 2.7702969125400836, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 1.8426838786502915, 2.5987161866535557, 0, 3300, 8, 6, 20.01, 0.01]
  - [34, 10, 1.8247474764128655, 2.7124836580542606, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 1.9295752180684342, 2.6308505665145923, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 1.997739184743604, 2.697101213384012, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.6511020441509974, 2.506256650969548, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 1.9292115108766748, 2.88340039320767, 0, 3825, 7, 6, 20.01, 0.01]
  - [39, 10, 2.0041130547328128, 2.9319661413672913, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 2.0911145389724037, 3.150089936407795, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.6076027640921868, 2.566215055758729, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 1.9462603458643193, 2.8491833998695513, 0, 4200, 7, 6, 20, 0]
  - [43, 10, 2.113330128889252, 2.86929519345036, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.911582183617016, 2.8097082177526223, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.854855713177862, 2.926339594249442, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.7473753657810476, 2.775177816038363, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.939130609255188, 2.9807786676250614, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.746137093721539, 2.8822430082740538, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.813798446060059, 2.87500323798408, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.923102398595294, 2.815919587145282, 0, 5000, 9, 6, 20, 0]
  - [51, 10, 1.9749781286630657, 2.91385125595031, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.8364394303503817, 2.953617374812153, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 2.0008310161848564, 2.950606438391386, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.7885580334380182, 2.7736970039475186, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 1.5323347945482326, 2.426330696678319, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.8310282242591884, 2.579670059518305, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.9863652597901194, 2.9448548904412784, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.8961210284250942, 2.895825081267681, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 2.0037841311527607, 3.060625316141663, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 1.65376917840313, 2.8865361161017984, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 1.6305269174392132, 2.6313239531304693, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.789149108646085, 2.5157450441987987, 0, 6200, 9, 6, 20, 0]
  - [63, 10, 2.061811336780094, 2.7331725593974903, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.8832494964845268, 2.7552720448351757, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.572765028376672, 2.6134682618414797, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 1.7320833091097925, 2.6101131506669994, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 1.7573301521111524, 2.772206763799702, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.0687436202067375, 2.8263575874101345, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.1403130573705256, 2.951791749862454, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 2.172811632207679, 2.928368884174376, 0, 7000, 8, 6, 20, 0]
  - [71, 10, 2.1092147654518, 2.7430206231772516, 0, 7100, 8, 6, 20.01, 0.01]
  - [72, 10, 2.0829201043315013, 2.999380662700374, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.7989843289713057, 2.8931452422219426, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 1.3574186464830946, 2.4898057701638017, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 1.4244346427469574, 2.5419258410423375, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.6646174867597976, 2.77348924595286, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.1626688309579385, 2.895418267591928, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 1.8727246491491945, 2.804797564360222, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 2.160857101524459, 3.391887540234344, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 2.5255335702653623, 3.235995482787813, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.046661224328312, 2.726770616193866, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.744616585668389, 2.904784670414191, 0, 8200, 5, 6, 20, 0]
  - [83, 10, 1.936851824052274, 2.8322472344802336, 0, 8300, 7, 6, 20.01, 0.01]
  - [84, 10, 1.7584214889117655, 2.6949454202339864, 0, 8400, 5, 6, 20, 0]
  - [85, 10, 2.1801054754017217, 2.704892038946962, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 1.9664335051426383, 2.85875040718084, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.7058143333956448, 2.4864566894250024, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.1166927484373774, 2.864486212552863, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 2.021181468311162, 2.8242846199795646, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 1.4753491020951188, 2.4331168352912935, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.6802052334975976, 2.961801175985058, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 1.9449825099038835, 2.9221558335320403, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 1.9376412695773897, 2.9962329214955385, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 1.8252571081338473, 2.661915018641251, 0, 9400, 9, 6, 20, 0]
  - [95, 10, 1.8477328179525725, 2.7142373332868615, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.9288206357379807, 2.495819642782663, 0, 9600, 7, 6, 20.01, 0.01]
  - [97, 10, 1.7031900537643483, 2.8424463491968965, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.6427092319053735, 2.6149186183464765, 0, 9800, 6, 6, 20, 0]
# checksum fnv1a64 436d46e4e2bfef12
