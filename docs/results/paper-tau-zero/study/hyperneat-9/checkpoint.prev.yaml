taugait_checkpoint: 1
generation: 99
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

rng: 9853626689457032068 4703609838853893592 11752973935084644105 7501023377053807779 14565778372319973357 18218746365778282568 2871879710216506097 1170310683046951461 6599343116931577514 16069929514058190313 6105775910211409209 3402736924740324120 4665094736082212140 5843754241090637156 14751541013126983736 10467398394548399893 10682518129918895636 16833612538473411848 16289934175618427589 17911803621481929229 7225748742107779516 10970592402300500085 8993465173187397227 3855969065463667044 17904949013222327351 11279877341627005902 2030946605235712729 7820108983702251940 3741376750094648395 236091543642302482 1115682668432062908 1797512069526934681 16812493779622917224 11512081292872658842 14465089545403833248 6582338450647716760 12661206632863612843 13678336002700107570 18427855790109732371 6954962879023307041 4979942951941245431 2876518342159048108 445550831020467776 7700221291045056035 17790436737875494102 15249913646248926096 11792052470499017115 6476243631263283663 628762060853705819 11075670115343594 312788661241198105 15864512160384149374 9079649079627442848 9386304096301984865 764639708650394647 10332442464695586557 4365032327486312095 18272660760140588935 12804404671410919468 2594994413161460861 2989163302767450135 17768053595074362658 18004481598677216538 6359436992282030087 11907963979406885872 17606348550592229306 13496046140891651014 5316020013497118373 4886239042380636594 5141687202000564053 16563719014323845197 16259800566967186249 10312019372109184789 16755650803617513695 11951958505222706580 9571179656237274098 11128084030137781115 15238436244255816351 16075239790824230787 2439304049016478880 17779649841052619708 14627657649614342669 4112096762538251464 15736231820636136633 16346947260687247558 14392375720187660347 13127344852466741684 1488250896197064854 10784501565476391068 13083544544919803315 16107265508497499355 9940173424771807490 10587539423743028882 11424953999792048468 11485839781242512892 9114718279421020643 17727944564137247126 17925383619079052758 16119400668388043993 6957002452433148397 9174256815032063174 12394017119415042298 13595559208669932474 8059084398331760180 16159177981976698207 6657810667099502261 17647735483916225548 9436046859431040226 10045012208598909270 12911275435787677992 16750562013567945851 8790293467635934588 1472690529566525254 10824594090595801647 3860698438100721982 10213888387753188865 9564083101307470470 10317748336667187249 8030344516295065979 12774709424562378522 11963941269761578794 722245469616684829 17555989027229539865 10434061572601239717 973767216686433070 18156286601312579927 13927854947462821767 14115967816706750801 7902741361498780745 10898578871372588598 15013742842221451259 6833321510433912865 14568575676189152524 17704019459836095315 15475341499308031521 11259891693725784954 166604664455108698 7964671720637455329 17871432344547835219 14221031106184694359 11562094725685150793 265650812952563467 15470565664805880420 4365134659239153527 8411541924809732593 5938952913891654228 15679743696511413472 1019885553953000407 15352665324613364391 5485444757252661381 4795341534821786177 2454023268826922246 13778541145298837173 12320513796894224658 5005528135429039163 9034730606146510382 5066395696507319123 14093637497666056508 5014474947159014021 8920999580637067393 571339794198186921 16819443081681328307 1416764724709447452 15901631856675988753 582725587026819524 16387677255157932829 11954133089745138824 17135847762946473867 15500337243721637489 10269285973882662413 10021163169194773672 8456811312359387524 6319492717779338995 5893342982810444628 2669391210653371347 12068875344374916148 15164275180370556788 18086480961027085201 3144923929548204698 12156137735101525764 5148309858879377923 396928899203107575 4088485628093385261 11702679554770948713 453449318811920012 11468535376513517355 13017255306326768730 8432576253651246631 8051750290109992654 252175278330291954 2277156494944265332 7570310605839549111 2331432120731565266 3881995029699022369 3321808691298964130 493445553122209393 10630981101347422861 10201486336490669851 2155158578822993152 10878136309537981532 6910326550509763264 251139284406052436 11500623882335914637 10810345016962962710 813104423455609085 230041660008576160 1811672685833619313 13379218957697742067 12895517177982270 5639487118026186500 16277796317020753533 1092587426126972687 14063637998015067311 4735092843885402967 4589971935214678801 5038842022156485655 2632682838789301754 8549609966717371540 13050278682050408694 972518253005572459 14799888574372021730 13649391649982796973 16515028312358806302 2709810464303325466 13059959849024117998 8038834712697612773 8839886218740439602 11640750420756369942 8483918838290444738 17043087391533688189 3001555417645919349 3416320286805837047 8596740376327978745 1162515520136493794 3642499095467357220 13784522494339744075 12834631561811211481 3147678970840363652 10884554359879281256 12590902099368744456 2344869990883888858 10077585213189861334 5168622212552281619 438068035379701878 8813104138747023482 483880320824549538 7235930819095710261 11743839671956754215 1049186024844635423 7557063027560187658 13792179235173281772 4985274825495535707 8373912830800464734 9218921746236675524 10189558662059377381 1244249491019223702 2943953631612290962 3688896815176944557 5374328567585670744 10569639732401789007 15733278893772592731 1742340819594475708 814979073757847289 14076003605476542453 3066464400236740054 12751895097730228094 10013610462750080083 15957123834633324080 4349791950054051671 1034387742357451223 7558454535777925370 3204726332116485165 515958769120722034 17826861991527156596 3031505598124923028 15067039593517061691 18067386354306669647 10859187318210255976 5628864564727615032 3486145748198553030 8871647996053141325 3445329639035038560 9340653271252601940 4230112792086551593 9062355129920797790 12353661829491447101 17001340467890799447 17104362913697981978 76607423548660589 13395779690423188736 4074635311547298417 13083964323727735983 13780472162323980590 14156285489151612501 10823265588474070336 10567085199263334765 13811477561553324658 2764612199779344134 8573657790500757864 8452170199055667362 4261760540661026467 17970232337300421366 12635720933511493749 4457112560954079845 3631367403027165106 12339963390731399081 16889328750352740025 11047460172332584061 12104838449754924589 1162577511853092265 16069262851606028296 1931170036920409068 133
next_genome_id: 10000
next_species_id: 60
threshold: 6
innovations:
  next_node: 14
  next_innovation: 29
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 11, 21], [1, 5, 1], [1, 6, 6], [1, 8, 20], [1, 12, 23], [2, 5, 2], [2, 6, 7], [2, 7, 28], [2, 8, 25], [2, 10, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 8, 14], [4, 5, 4], [4, 6, 9], [4, 9, 15], [7, 6, 11], [8, 5, 17], [8, 6, 13], [8, 13, 26], [9, 6, 16], [10, 6, 19], [11, 8, 22], [12, 5, 24], [13, 6, 27]]
  splits: [[0, 6, 8], [0, 8, 11], [1, 5, 12], [2, 6, 10], [3, 6, 7], [4, 6, 9], [8, 6, 13]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3266549107987463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49345195129475006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09642666602811045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0046524255842213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.55547086205879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4017503369151132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9534300632853594, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.29671926252500735, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.584448216285066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39964274889504153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.444002691929934, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.416791769650768, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9773316685967227, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.665762013061377, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9088039857307475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.2493093716579557, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4942057520590212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.050097423028586, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.761960079434827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49551300169668555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.899852270396422, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30931457605168294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1139497516907304, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.400328346157237, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9120502674372342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06198351354686593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0046524255842213, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.817068808034367, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.7996706724749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05458813011613062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6125063755539917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.178503993051973, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.06977417854298273, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.878061506962523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.025239545510478183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14482868091144285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.0167654103726202, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.4701873042044585, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7768255190331549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0602447111064, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8780320124133052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10520185584258557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.343853330119638, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.0167654103726202, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9014805515857783, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7738908649148724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8227691431165859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.155813349564438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.068642762061368, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.889034174428228, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.584448216285066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.013837438849071883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8619833144280484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10929204297728463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.0167654103726202, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.3761612848775605, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.584448216285066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21245294855740843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8003597997838179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.162538620114089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.462663973262062, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.0899784252209108, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205115032836987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8648485644901838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2695709822798145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9287843982754335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.908521542962613, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -1.8529940525699145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -1.7060261890858173, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.094416183313271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8478708363398308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5971604335646328, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 1.0872158468300546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3295179573493356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8583853869377476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.970778603361273, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6395253181892191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0046524255842213, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8703106649932657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.042626419489662615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.464367773102222, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.593404433432641, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9945765932829693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.8678430958888489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7493225846099492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45832467243586783, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2288399625691144, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2224707471290812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5828533085058201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1223482476048172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9534300632853594, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.584448216285066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.00931943406778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.26502259558561525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.2493093716579557, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41288230926878744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010542053954592012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30757979889818793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3985386275458307, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.095754368581973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5911799028683307, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6946997484953225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.768644550029315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5082244777118718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9984508841541142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39964274889504153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1804195567304436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4219108431971725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.2493093716579557, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.932614757647774, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5776694874324368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20034415518129067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0046524255842213, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.8913825794517942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9807523657848168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6640038541045546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3102790171308082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.030709081758041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5295255275921891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9775829114364047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.0167654103726202, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.38740173134589695, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.626104488161456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4771160916972763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9561196233078673, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.5113248343926436, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.168669656414535, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.5246154500495323, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2137691269715711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.3002913925129111, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.263941430181299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6386414983995891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2779027157290395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.543759007662425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8031573240287913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.590286990452524, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.0167654103726202, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9014805515857783, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.63091597339817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.292599299099871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.042626419489662615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.8453041247041972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30482369185858976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8040924122629693, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.584448216285066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9829830359198493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39964274889504153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.627696800813658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4689924838679096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.401017307106427, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.09882414598753728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5789347510895383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8459672786461496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.4906108028145635, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9046499588394155, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0118651929972895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sine}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5780337584011288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6669607660132995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.787886545887021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5509464099712345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5684990219075496, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.19168544853269198, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9721337680514592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7324914563876685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.787886545887021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5183620388867922, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6591361546809978, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6709193561231952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4392761074313505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.995176903633836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5912494266009054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1486810364941542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8979944086731315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6256331140306091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5019406385776506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6669607660132995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.257351351648792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0996052485378245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7283747297197005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.687810518778727, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.38991899553961884, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21199912311309158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6750469968430755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3910957073619277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.048926167371448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4921843650860203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.23857904910426742, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.2531769019752774, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8896120013361817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9853675943768861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6669607660132995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10226942756696866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5859272308306722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.103953958044909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7289001081134033, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.5790095464291136, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.19168544853269198, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.045897163272105024, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6850045408558167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.289806078526871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5388290295702522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5509464099712345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7289001081134033, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.19168544853269198, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.5497697024277345, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21199912311309158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.28812674245165004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.192361539209623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.100211925426172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8704869275636584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.1118193032482813, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.006548744340892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4256000917959475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7119621163524466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1674948569772048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.787886545887021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5509464099712345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7289001081134033, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.4947648682026216, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.19168544853269198, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20974698923373405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.503588949725642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0018063209326704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.067996233936558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.287336642371759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.100211925426172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2461324493117942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8031385752116034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.678479847084866, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.9615906431933063, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.7613083049496057, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6389732958071455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8712114115182461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42616522561876446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.100211925426172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7793288064169979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4800826106940113, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.2531769019752774, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2259638485338793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.787886545887021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.06070091489856844, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.191146530258949, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.029381339829425396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9371357191669977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5748048822199114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.90478781842052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.8155073805629793, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9361572796616209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0118651929972895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3588124012012652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0968501554768477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5509464099712345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7289001081134033, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0634936478341603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427971843201619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3829089178559095, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.0016426023253504, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2659968089472997, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21698482687090564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3801101695114445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.887234232757171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0384701947323607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3244438511374845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39379108192267853, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.711567859257219, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4388109817842983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4247124129053058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12724569213148063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.075207714817595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2646222740510893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427971843201619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.377005863110434, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.4124939106235316, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2659916733489179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15050410415788873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.9677679057760418, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.2921133170095984, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.882483603025414, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1114154546067656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.651146905581427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427971843201619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.2863498477731663, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.9159245367595965, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.87803680089692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1769190091066094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.583151657894498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.102658895756453, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.190282439448522, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.11776189259871828, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160345359198655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1111625326090324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34531307693408414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.075207714817595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.976586564327188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4995578402240453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.3060934032487888, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.06275088714833266, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7134188198810102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9017632533112392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46571604274635325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.782778560914538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.6119518477974597, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.190282439448522, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.11776189259871828, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.755154666082416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9017632533112392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.49073936909654026, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2081847796328655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06785837588056609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.887234232757171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.539495493741113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.244638549789041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.851129496027346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.6119518477974597, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.190282439448522, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 3.5940976169700685, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.3471648551948943, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160345359198655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2474043584729677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.532595532887685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.075207714817595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.976586564327188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.280598559856841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.89719881001857, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.4320949412587579, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.456209275227411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06785837588056609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34531307693408414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.510264447164178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.976586564327188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4106069898875178, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.139485281228323, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.3560673279597881, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.06275088714833266, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.74262800839711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4582520100370823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5378909771248183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.537951627130862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9748371063238914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9123364311598534, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.5988492668544407, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.540804467537629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2397992214000378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4286228139990278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8498278494348308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1997459850724172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7798402020832222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9123364311598534, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 3.1207007102676623, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.7997852996788364, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6761417834292875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0776088193281044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06785837588056609, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3529723554694515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.510264447164178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.976586564327188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1249220773452124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.372089047486215, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.05357617280456495, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.3963186319955701, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7021824660484284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5704552457730865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0407175906498343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5881516393847201, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.386989197099958, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.6765261117258103, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9432056683574155, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1909640625386535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.830652830347644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20024371509205685, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.3194962854871073, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3475632164695309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3212649457851392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.887234232757171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7467456912221108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.510264447164178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.851129496027346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.727028553257258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.005854449699774, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9812859984123887, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.996206063279484, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9991683813423886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9846720836514947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427971843201619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.2408611676978185, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6204329172868221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9502990455548408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 3.1262141055969117, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.9956913040307662, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9409849561615076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0680486488815244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3976253366473295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.8020642115286107, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.092670723925275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38499332061500147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5286097833186327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8977209822385734, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27222510257216187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0867451122456258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.003753354377973972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.419763437276954, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.0706525648414438, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.914451377659792, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.543481441566741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348953012314976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.027304318705359376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1763233128129398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9378609791485201, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298072364142186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.6465420080608135, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.228119586106146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.007396096955037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0958872159540154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6588156280376465, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.7414680701799883, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.469594720004468, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.252541431766229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.050524783993016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3344921752223489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13686023479034892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.9195611905468537, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1326385241920756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.309930986524128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8313522265218871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1954584146864795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0014011902836177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.7603023445021373, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.9564028910623623, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.7262822389752337, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18139027154966514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.384363896850297, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.046443375828138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6235404734607939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14716123289837602, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9099477451627196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1947769059215514, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.9043126812292883, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.622041480051113, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.906841694004887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.700173719157782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42361411250539854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5907460259234549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6858272472031364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28777227346698153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05747772716747246, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.657296048382018, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9607894079430568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3362672813941867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6640487567085669, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.695939249097991, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7322820716833087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1977479349637665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.7653792267816555, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.265104405779772, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.588997893920476, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.334572640487364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45109045610969245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.15829306121346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.1870229571896505, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.64566076106832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4799568502931897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.718775490828335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8742297031124565, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.0981443901999595, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.762924395056544, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.3044857395861432, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9126539960023061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.619660186293559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0068139718001867, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.357047292996584, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.5724953944209195, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132029821975928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479828725032472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2644007624659115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2496524336930452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.326479667151387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9467364791191587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2313419966429608, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7768166864408768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2819384246549173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.003557004886535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.7166832524405017, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9797981601507296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7798474175961656, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.703645445753749, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.448505390749455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.6110008282414969, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3735090931048173, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16511174549593044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1944856416260614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.601386094440996, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.54119302342618, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.798013928079747, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.39967055373697213, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49545122157229193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7740170972839908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5080912134824573, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.579685089650096, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.478477393431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23934614743549004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6789771464770347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0043468411416887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03412159120466826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35390355017076913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5581963501886531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22409587394092156, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8712808906787095, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.036275095659192846, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.486903288731226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4923481719813204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23934614743549004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5368879298506202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14923384193715866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8223674425883976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018644381531213505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35948463645941287, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.413448303935119, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.036275095659192846, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.478477393431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8352515155543301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23934614743549004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.243232261039034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.311499618116094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03412159120466826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3889629093329108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5581963501886531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22627267425023054, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.194647939730741, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.093533201436151, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.478477393431964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3043637232624987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23934614743549004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5368879298506202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03412159120466826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3889629093329108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5581963501886531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22627267425023054, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.0615742627987266, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.263663268239243, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.036275095659192846, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.02053482932316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.013429035381654186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5368879298506202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03412159120466826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3889629093329108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5581963501886531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22627267425023054, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.413448303935119, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.036275095659192846, enabled: true}
species:
  - id: 24
    best_fitness: 10
    last_improved: 65
    created: 54
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932]
    representative:
      id: 9824
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 8, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -5.205888633297031, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2241536655348828, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5209677097963648, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.04290434812231554, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
        - {innovation: 6, source: 1, target: 6, weight: 0.714346777235483, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9554126821067663, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.20192776509723298, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 46
    best_fitness: 8.882381917802379
    last_improved: 97
    created: 87
    members: [9933, 9934, 9935, 9936, 9937, 9939, 9941, 9942, 9944, 9945, 9946, 9947, 9948, 9987, 9988, 9989, 9990, 9991, 9993, 9994]
    representative:
      id: 9856
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: sigmoid}
        - {id: 8, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.369604710309905, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3746931725020803, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.502016492651001, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.6109262005019103, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.9700996716079815, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.345938535074904, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2757846740526264, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.761947116480738, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 0.0555525883703476, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 47
    best_fitness: 10
    last_improved: 94
    created: 87
    members: [9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9962, 9963, 9965, 9966, 9968, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9879
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: hidden, activation: sigmoid}
        - {id: 8, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.478477393431964, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.23934614743549004, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.03412159120466826, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.012370585335759, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.7402321014675928, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07427210650169203, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 2.0620645505861366, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -2.632524355329488, enabled: true}
  - id: 51
    best_fitness: 10
    last_improved: 93
    created: 91
    members: [9961, 9964, 9967, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986]
    representative:
      id: 9893
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: hidden, activation: cosine}
        - {id: 8, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 57
    best_fitness: 0.8711004515197345
    last_improved: 98
    created: 98
    members: [9938, 9940, 9943, 9992]
    representative:
      id: 9866
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: sigmoid}
        - {id: 8, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 59
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9913]
    representative:
      id: 9913
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 8, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.35205115032836987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8648485644901838, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2695709822798145, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9287843982754335, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.908521542962613, enabled: false}
        - {innovation: 6, source: 1, target: 6, weight: -1.8529940525699145, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3941242556344822, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: -1.7060261890858173, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 355
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05951274461760181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4599645304577085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5119589875607379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.760351819108311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002186828804681684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3452506083917942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12132812824368433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2510217045950099, enabled: true}
history:
  - [0, 3.705774170885376, 0.06597720899474617, 0.42961954593679896, 0, 79, 1, 6, 10, 0]
  - [1, 8.531191099062038, 0.2778008380448367, 1.1099224885330758, 0, 146, 1, 6, 10, 0]
  - [2, 8.531191099062038, 0.9550324008959802, 1.9909138248316411, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 10, 1.4005429335165025, 2.4407929870579066, 0, 355, 1, 6, 10.19, 0.14]
  - [4, 10, 2.4218555422700847, 3.094295580573272, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.8358058458365678, 2.665188859974441, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.8492371738581206, 2.509179705498019, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9497982063240016, 2.75846567017823, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.7294036268981972, 2.4792664735843295, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.7298784567776964, 2.251996487432855, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.078199791267929, 2.640674863630584, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.568338921337707, 2.958582478905188, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.0410104007990713, 2.637548662104952, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.719880343344207, 2.1257284278921498, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.1809124479345563, 2.8272981833464823, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 1.8983554240584128, 2.5108740062705306, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 1.5620964007374698, 2.3441252506578474, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.0691502715430414, 2.513400565678529, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 2.105363278589856, 2.433414313149785, 0, 1800, 2, 6, 10.09, 0.1]
  - [19, 10, 1.87708378163043, 2.4045286780358452, 0, 1900, 2, 6, 10.41, 0.43]
  - [20, 10, 2.544813411115237, 2.665623999613705, 0, 2000, 2, 6, 10.5, 0.6]
  - [21, 10, 2.436139724394674, 2.8474621376037876, 0, 2100, 1, 6, 10.54, 0.59]
  - [22, 10, 2.9170337848226358, 3.300959354386949, 0, 2200, 2, 6, 10.32, 0.5]
  - [23, 10, 3.187733466550398, 3.175648397598523, 0, 2300, 3, 6, 11.13, 0.93]
  - [24, 10, 2.5106526849924773, 2.8961076944724917, 0, 2400, 2, 6, 11.12, 0.95]
  - [25, 10, 2.3687310127643326, 3.365239419486352, 0, 2500, 2, 6, 10.38, 0.33]
  - [26, 10, 1.9294982821610305, 2.749603693748313, 0, 2600, 2, 6, 10.35, 0.34]
  - [27, 10, 2.107205199890833, 2.8853160502566015, 0, 2700, 3, 6, 10.53, 0.46]
  - [28, 10, 3.7918398706968572, 3.3672953699223833, 0, 2800, 4, 6, 10.86, 0.85]
  - [29, 10, 3.240748840441091, 3.470215887132157, 0, 2900, 2, 6, 10.71, 0.67]
  - [30, 10, 3.1408755071460974, 3.407490083997212, 0, 3000, 2, 6, 10.84, 0.66]
  - [31, 10, 3.356542720727898, 3.5779677369900513, 0, 3100, 2, 6, 10.83, 0.68]
  - [32, 10, 3.1817529287794133, 3.5771894486900053, 0, 3200, 4, 6, 10.61, 0.52]
  - [33, 10, 3.452719721723404, 3.5404103393198, 0, 3300, 3, 6, 11.16, 0.82]
  - [34, 10, 3.0790223675155266, 3.547474269881381, 0, 3400, 3, 6, 11.08, 0.78]
  - [35, 10, 3.7132002602757397, 3.693254573979656, 0, 3500, 3, 6, 11.31, 0.93]
  - [36, 10, 3.094478367796819, 3.6796958585807684, 0, 3600, 5, 6, 11.01, 0.63]
  - [37, 10, 2.743400551858974, 3.1929593519328465, 0, 3700, 5, 6, 11.2, 0.84]
  - [38, 10, 3.0656849488634976, 3.170525518960907, 0, 3800, 5, 6, 11.1, 0.87]
  - [39, 10, 3.3573275101263436, 3.4301297310936385, 0, 3900, 5, 6, 11.26, 0.91]
  - [40, 10, 2.756498021497773, 3.0544371684263094, 0, 4000, 7, 6, 11.38, 0.95]
  - [41, 10, 3.0977405655817023, 3.3160786960005475, 0, 4100, 5, 6, 11.42, 0.96]
  - [42, 10, 2.8137678162270747, 3.106845630469004, 0, 4200, 4, 6, 11.65, 0.9]
  - [43, 10, 2.8057623351752254, 2.937450730341098, 0, 4300, 5, 6, 11.55, 0.78]
  - [44, 10, 2.727749342602521, 2.9980903368163254, 0, 4400, 5, 6, 11.66, 0.83]
  - [45, 10, 2.9692082650386618, 3.315622369171918, 0, 4500, 3, 6, 11.76, 1]
  - [46, 10, 3.874369723930264, 3.7902539631214562, 0, 4600, 3, 6, 11.62, 1]
  - [47, 10, 2.6988523226641417, 3.233720843336687, 0, 4700, 3, 6, 12, 1]
  - [48, 10, 2.4845372462813784, 3.2002995851206073, 0, 4800, 4, 6, 12.34, 1]
  - [49, 10, 2.9971414783470243, 3.2114428590173687, 0, 4900, 4, 6, 12.78, 1]
  - [50, 10, 3.01489489979832, 3.257874248802982, 0, 5000, 4, 6, 12.19, 1]
  - [51, 10, 3.123937762016144, 3.313925269414167, 0, 5100, 3, 6, 12.05, 1]
  - [52, 10, 3.1063596099857413, 3.387846556617494, 0, 5200, 2, 6, 11.76, 1]
  - [53, 10, 3.2713076015154376, 3.4121402314741993, 0, 5300, 3, 6, 11.65, 1]
  - [54, 10, 3.053012472253548, 3.2186943302316053, 0, 5400, 5, 6, 11.32, 1]
  - [55, 10, 3.0063710466757168, 3.471683469272089, 0, 5500, 7, 6, 11.34, 1.01]
  - [56, 10, 2.927219818473775, 3.303980491055805, 0, 5600, 6, 6, 11.33, 1]
  - [57, 10, 2.383545976941124, 2.9261546795468, 0, 5700, 3, 6, 11.37, 1]
  - [58, 10, 2.6992734160571694, 2.9574086153472563, 0, 5800, 4, 6, 11.49, 1]
  - [59, 10, 2.888774636217538, 3.464903427779454, 0, 5900, 4, 6, 11.29, 1]
  - [60, 10, 2.632511289118375, 3.1379428756800287, 0, 6000, 5, 6, 11.47, 1]
  - [61, 10, 2.8814175689238204, 3.0471694575206563, 0, 6100, 3, 6, 11.74, 1]
  - [62, 10, 2.436632853059633, 3.003098261373067, 0, 6200, 3, 6, 11.66, 1.01]
  - [63, 10, 3.006736116902882, 3.0464194082982017, 0, 6300, 3, 6, 11.55, 1]
  - [64, 10, 3.038289390558852, 3.491660830167496, 0, 6400, 3, 6, 11.55, 1]
  - [65, 10, 3.3526491253019044, 3.5343380756922533, 0, 6500, 3, 6, 11.49, 1]
  - [66, 10, 3.4845377727496714, 3.650776171240542, 0, 6600, 4, 6, 11.41, 1]
  - [67, 10, 2.824614955302601, 3.30075598547005, 0, 6700, 4, 6, 11.32, 1]
  - [68, 10, 3.1097014817874338, 3.2934681096362364, 0, 6800, 7, 6, 11.43, 1]
  - [69, 10, 2.9127772786170505, 3.5784899867931337, 0, 6900, 6, 6, 11.39, 1]
  - [70, 10, 2.7182770023024148, 3.1467406758215013, 0, 7000, 6, 6, 11.42, 1]
  - [71, 10, 3.0815690113763092, 3.6813327730831826, 0, 7100, 6, 6, 11.7, 1]
  - [72, 10, 2.6372915692916807, 3.4405110862708574, 0, 7200, 6, 6, 11.73, 1]
  - [73, 10, 2.773939117555725, 3.437048658098344, 0, 7300, 7, 6, 11.51, 1]
  - [74, 10, 3.4315184821299844, 3.3500188424339323, 0, 7400, 6, 6, 11.43, 1.01]
  - [75, 10, 2.884260604390218, 3.327518618022328, 0, 7500, 6, 6, 11.41, 1]
  - [76, 10, 2.552641873979043, 3.4097133092146525, 0, 7600, 6, 6, 11.16, 1]
  - [77, 10, 2.8720249432079794, 3.3853440242768293, 0, 7700, 5, 6, 11.21, 1]
  - [78, 10, 2.8191663119414643, 3.5984571700619914, 0, 7800, 6, 6, 11.46, 1.01]
  - [79, 10, 2.934107103265583, 3.11502134307834, 0, 7906, 6, 6, 11.27, 1.04]
  - [80, 10, 3.648234480168826, 3.6566044236115998, 0, 8000, 6, 6, 11.38, 1.04]
  - [81, 10, 3.6873538221717994, 3.682026475815851, 0, 8100, 5, 6, 11.46, 1.06]
  - [82, 10, 3.40642700028712, 3.7935111796440144, 0, 8200, 4, 6, 11.92, 1.18]
  - [83, 10, 3.0850167573683613, 3.5480202513416117, 0, 8300, 5, 6, 11.97, 1.21]
  - [84, 10, 3.2940917360292024, 3.740738536218245, 0, 8400, 4, 6, 12.03, 1.23]
  - [85, 10, 3.5455929208113623, 3.8141801443509435, 0, 8500, 4, 6, 12.18, 1.26]
  - [86, 10, 2.9522567092195318, 3.6591228807222844, 0, 8600, 3, 6, 11.97, 1.22]
  - [87, 10, 3.601733073192552, 3.796772797408593, 0, 8700, 5, 6, 11.82, 1.2]
  - [88, 10, 2.4303953539446748, 3.173009200682131, 0, 8800, 5, 6, 11.92, 1.18]
  - [89, 10, 2.2879173115271474, 3.0468166550366704, 0, 8900, 5, 6, 11.76, 1.14]
  - [90, 10, 2.499078522653415, 3.073570169137279, 0, 9000, 7, 6, 12.17, 1.29]
  - [91, 10, 1.8901780984017464, 2.8009747938650995, 0, 9100, 6, 6, 12.39, 1.43]
  - [92, 10, 2.3047332760951873, 3.0749074653387805, 0, 9200, 6, 6, 12.09, 1.26]
  - [93, 10, 1.9871081188030206, 2.7894728577596317, 0, 9300, 6, 6, 12.52, 1.35]
  - [94, 10, 1.8718493550974855, 2.5028056856481324, 0, 9400, 5, 6, 12.95, 1.51]
  - [95, 10, 2.1840094062314437, 2.8377148055341928, 0, 9500, 6, 6, 13.05, 1.59]
  - [96, 10, 2.8895008425525845, 3.2018978160833322, 0, 9600, 7, 6, 12.77, 1.52]
  - [97, 10, 3.17743328797553, 3.5360901814741363, 0, 9700, 6, 6, 12.96, 1.56]
  - [98, 10, 2.54547856519514, 3.368752966825349, 0, 9800, 7, 6, 12.57, 1.45]
# checksum fnv1a64 5d5e28f6aaadf64a
