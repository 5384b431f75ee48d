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

rng: 5478542649897458152 4752093586491292755 14039236830221946486 5623641966633220809 6241396084628513241 2131457153757256784 3745340689754009383 5180676489582073591 12643956514380902711 7139532564565210794 8766221358477184553 8935459143614117373 10272020381278862245 11782761053972564742 1300603308119265607 7372613975885177844 12156988874082724130 10139918346763614411 11820221513912183761 2146396696692985067 8258490906703255912 513389018866891522 10488495672425701955 16735701497834952085 17862172058101896451 15800751002057133177 14316517553260630155 15271703902082966023 2925195664260808212 13142884650551954942 4772946490788353786 11819961995005282064 2115048914043459098 11622680809513373109 5862532834067254944 10556528816260259795 5437038452136877516 10449904654811573129 16436837885212158558 11017103906795829005 9758746191209613628 410361007382342414 13464552043721322264 9871756317984223070 9065964556774187659 5218084201724233081 4080086466971654262 9199273535517589624 9986985161936166935 2075203054961140692 2964100213873849657 4750490780357753942 15505248588820735806 6622433304391386840 5582751908778851862 12982227093002211495 2566595972703220139 18335424406336270919 14145335910302352764 13494074877094125127 11899087145690105135 13765940289472196321 11948441964496161001 12012438052740578470 502780945696997162 5223425537404479851 2208409958689765505 4709515894168206441 2459196410942040204 3698478223359428281 545425324726334946 3566156731199044220 2013331340136906264 620180905966379513 14338976502043161435 8301238147851402955 2741664242027471714 11658022857975621332 10114331300994347214 15910844281995524402 11883570573453231590 18345727695317811309 12153733448092192285 18126674112346923687 5728292721712622686 17810031974847911531 10073524977472348520 13383319940052599033 11014517078453949959 14190097265876466731 15941118982521758259 15637707758963938859 8542132611124354115 2427601043429808518 17649482125758314489 1762560025222282438 8347773979185974808 13460107345470870256 10006116771487172618 6473688185961422736 8218968872163684073 10591176424299099225 18115781114329122304 14872981154058412096 5453089323667254049 7253735510972610837 7491535512697693625 8122569600181559561 3256671542879690298 8507659196758840600 6194393561473832048 10600595898760140855 16619763099120372153 8804716251292400051 7586416350959007513 7387651597387530375 822606928623169335 13222406744116113766 4258780453464398132 7659599785043260714 17027865646620692805 12567389475822297517 1175276991614492776 11101093388795665407 15743409661367983690 1483779589162239 15204132695128116674 12941970755042761862 13997325033464802134 1850503439324412960 2526549796017415688 6154612744055954375 5038318908837653320 3246046063794633339 2056753448585755377 3751941800229622275 9468225683455707880 4169255634358091541 5258502173752180710 15660350813946115237 16649128219502974933 15668056016620280836 543526579719376141 7821046857015401405 7679261596121819845 1816877983823733005 14352981498811339826 501339401000608221 1580075105622745353 2708472137295115639 14428829182921967418 9988604212603817767 5829461169173636556 10953991556948226079 4854982247819487932 5641143255277065559 2799333264656943173 15314714367544757592 5352089806437590508 131833484760236469 18029987013163826654 8945624045303869654 9990425549719584562 16894213388955892035 1440059466257617042 5824741163244338143 3574508645327912528 266047645288709115 12803937353628631501 9948149367175105264 9559326585854113665 18170104780938225366 13107520522454099200 10847495084679944570 13983561200116313823 1465244651098893581 15411405329983756234 3860459668327379728 4203216916986773779 16729113843173813914 3780732259166450852 4305826149691557906 6526936187256997411 13542505088494164108 13622594379990334835 1153835058923135267 9269769493815574050 7191906192128685669 17861238657864193394 3424739137144880782 4863727049031920342 248946981939455798 5561555578628145188 7764105661545633611 12604925658856988587 3963908995673901653 5937850137999530059 9304608901575919058 7477835258649087414 10106430990335129130 5051297830620828702 12935451819351620877 18005850227488300018 13784048516682145770 14134273708502511719 3446503367450059249 11550663309227737722 7001090863055917162 5535956268476129048 11566941271398805126 12707861619076602539 11147468196226711889 7035079667876772083 5316494697856029568 3409253513095695248 6154813578259226810 9280089063495388634 18163614159857931097 8145459515886817633 10362261150655205247 8286459143539364160 4341583292424115254 635730650207866845 16979012053087250519 4467158754499983555 8425789513068591765 3440573466516278294 17545946485425151066 15935372071894133277 618924799888510232 2917136284404285809 655468901702426250 3434207763507842418 6194872397467852657 4493872884479205069 15051421301640700724 15691042748550702646 10869622557882522255 8726239334665561439 625365379514740282 15398661849759439303 8227830808116328689 12040589616033360099 8520635734108744607 5861349965932032165 15962255878685453485 12346102424589791477 10980538047433547455 8920511112504718496 4293851129722581937 870530942977590785 17579852223235763494 4130143982639319106 6939959422226549269 10993535311442312176 12861623459402612461 17465150162723761902 11714385239365908225 226961318235504998 5224042066470780261 12751204593642858824 9887423869743907708 15651436192386601557 4112344797830894489 14919499485554050766 8609427623625750015 10432630250956601381 253907512144472538 9952179015431536268 338428222453002885 2282111167240686785 14273802386879863426 9230088975294750843 17827237156929193348 11188792615110900114 5741157296591875169 11486315418626583804 7498866246404341093 11529180471717695271 12944422733380233299 5271570948859405284 13847220707565451919 4989448191950737717 3245392832155484105 2545938823012766912 9818119020061442056 288194733081181393 3667616469424423464 13743298205226933499 17654462628161428966 17041307683908533350 12559039872988956141 6591141611399323437 13652944687950906625 14682931560723083337 10340310996654298307 7160545137110248434 12711797262398426220 3131212273716109940 1633683602575053257 15941062906350945462 10589315852268469251 13934772179541354717 12317339034991236156 15398356291274176017 798468210808744018 10890585184890237971 5772500524126689306 2963638238001933156 13479908204673150223 13932006449668467221 5706584092915194275 10
next_genome_id: 10000
next_species_id: 188
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 6, 23], [11, 8, 25], [12, 8, 27], [13, 6, 29]]
  splits: [[0, 6, 10], [0, 8, 11], [1, 6, 9], [2, 6, 13], [3, 8, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6504100259324305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1340958582843497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.256758004617462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1254660166083914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2203426341428973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.673845072639361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.947827941281107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8413426725949655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18935071858096042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.081557971157401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9281652962047051, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8550664046500756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3243404347190832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.575744768269665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47159488324115617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.230421757423744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3813006093415937, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5107380636673083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9699951312241748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.181512238809373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9363947747698802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8222377446578388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.348824738430479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49719500760305174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8874352950473832, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0348380507155075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08229494171283608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7469882537894446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0993538288018248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11780068391705173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4142688525933539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9595898631358357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.795281229494003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08539919161486603, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.288465270043247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3310184708617525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5377332351559911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07665322151970269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0024610963340880865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3971888039446236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.047941681546221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7974469252359642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1737709543156245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6583667710963934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.534742364194697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7177658708360771, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8383512836845208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.09189373302436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.01392353815954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2629242649877224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10006294578384611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0855145186922586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.617088346721372, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17920260771615945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5166697626636965, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2072184143327367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08414059845925892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31816240996422945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.314639336977898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08730750201349302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06897603211375695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25825154204406076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.167233015116542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7084417431496943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3426284454242949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4975440121988695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.562304933189033, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.004557425961299752, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7573997263629715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1975802626024201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.028745002193446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6868293174350932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7469403465339703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4345654729795799, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2264678727494505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.042787493717861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0837417334908985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9418048830484866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13748830419183267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3654765615741446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10180515433129322, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8741352040802766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13784710634021052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22901587493975267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2406920046871323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5653673747388352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19806241953765963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8222270034721884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35006122607767176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08723734745636455, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19912386457187625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.726652024827239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.6739196682745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1571870614487683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6452251926006887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3154614573220953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03225555524267655, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.607447681186019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.485102865311882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1223890856204777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8033678009481466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.351398893878874, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8938929546683643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6925233139939025, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.084488810723527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9279912304670173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.975196998306523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9137433953683649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.936226270782162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.440240557451322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2113781528422196, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3191264843377137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.040924356266424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.826910151859016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01846410592753353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7154061396310447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2986193231276394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37849554136357766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028188133174953944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2346945203584951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9949343274551492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.579079096226808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2518576361804863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1689110204345834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3552336611224568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34821895409824055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6996440304897034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.111451297925246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9569909158255194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3838306712097403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13050324844448524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4542103352596016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4982626437929639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.388688042609013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6772086431987987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7579569530866181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4088590156763572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32517805675908984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5891763199678783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.113469124348251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.998184417848303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8876200931242506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9124905785295334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20735419344045702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1265448917444907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7771815557160064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.628464130275348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.357255625642781, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8067124062667619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5100441811080123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5486487269728935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03647670171406253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.741628491703579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9271132347033566, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.177160586336806, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4174967025318246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08212517036367728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0738168149479054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3183323329920547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9107065290661596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.314961304749576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2387829780973169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7259856549683004, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2140574459401179, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.186037778623656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2485032276385295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02148758295457842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5189759518683378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1453275668572656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7713362746837795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8916242262814145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5429108429751643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06526867211937679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23034222354318853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45886930828667505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.9369443212553508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3368386709223039, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22337889553696974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3542782114940236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43219836939353073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23155778324711768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7816613011834412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0036456067605728, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5224710755796502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14013173830586387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23761150703484857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45426251511633464, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.202887073794033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.048633672343523504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0875076331959746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.763775938182895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5427108903644022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1471482251091842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.033946162670334, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.512436699050898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35310798601123833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0535673815828717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6257516876068862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0604125485544604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9252683655612589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1936560958200424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1424035405516026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11204763774053239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8883966517883568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.956133947859891, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19421292888873204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28933895106950874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18023668851121655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6286048545536842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8791860709965094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5981687241073275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22252598641322727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.089828199042817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5018112941610419, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43587743110589294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.041103872378744355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8290993344039908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5788904560097201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006805500256412911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18264487312669017, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8584906689894483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.057094093716836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7120853315132902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.884418592601419, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5553367650104972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.955321270959633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5325798941132676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08628940238413274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3064486735571395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.264167430803035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6716392461078181, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.262351179848584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7146049894590475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3997332630943943, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9006035945528337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.769098830335861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5519020829721781, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.436125356132467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5843530859491332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6928929860670515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8568857019397387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.808849735742077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7631587357875254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.034211000481373294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7758313351546324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08004615431221959, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6864195987040356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09067956608312269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3033596002930566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04526301358490817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.71909726813275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.826880033480262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4850676791549371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9704805413785604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06536379709914084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5703813146927563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.440235386024936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9236246872732781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48191159805787953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17214710427313618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.49819532141750816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8586408232236986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.335921280775823, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0731507680684014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37296828008520144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020078427666779614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5484107253253476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08645497695635718, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3451341378772336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7313932907990479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.050701561261227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4918698807345949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35979007141264385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0768805677959942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.161260364136169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9128115536316296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35200849428429004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3872722081528455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36423763827079014, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.174195819037992, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7613540999983559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4242921679653944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8866775556456633, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.395633143949955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3689593791550485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.120733975535649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.052085752392981854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7392238225825845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5564255185086513, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6051961991329726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.466321775517217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9280823091433856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.379561643472226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3586315910879657, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7850561822593491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7756499574380373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051104557806442685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.250229024842987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8425458082682993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.335148407926195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07222345499666534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29018372267032244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3792621666404217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5151558207162577, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8137544676421453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.547037682957298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8189337156704855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0309733672114583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14776725131703614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17757139955145507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1168912239163946, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4080567424452017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6157685105009323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09682545534968223, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.192271475630158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4750315391447435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7167974358093371, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8021445249341768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.036709339567324084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7029899047182204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.857286924629249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8056263203183358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8437657320277256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.403432954625115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7928056381611936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06934064363111814, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5415485448231748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05925729914654368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1179157951724275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.076751635449258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5722988462284928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8023275904124585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12997215969820305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30088035458665535, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6469862524996466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07958476459804359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8918827159916605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7802477888470816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5360663653711358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7151236154782106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.022717702269523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3860866916444452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6234755696505243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0867696905148034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.319485000768146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3022487150821269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09507410753310859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9509233284252938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.486683226256689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7470290088604821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2786383856380354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3185056119806586, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8199304315529155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0420230195498768, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2543805026949097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21403175508444622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6889139560726822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0642574636216812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4593448755836373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.044819177186003784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0396461139388622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48216639479347334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9310218653433149, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07714666631950595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4611013104022279, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6257424682942054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5248070016442447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -5.016982531055844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03896757939702544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.756886306579997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2664735349044585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49113159611481194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7190428286410859, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24100086298066525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.801696503099828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7173958341563282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3002928222098333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1345299922610046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3784123792085699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5809624818671835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.498505275398601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.88761307268261, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7148484118254814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30077785269042157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.595616059855127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.476366095500545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.816393726026926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0820588097369265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0256548869507993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3041430949111377, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2477799466983654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.071761342362567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3195526604656813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10306710453795645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5229843756229376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2054100727417216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2989925653887084, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9629373626389002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.933984072271185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4191723322091114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9507967720960584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9500799467812266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.845279251888293, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.999649201038069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2153944586306147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.390233582959661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09179190599667095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17966121532468637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.231369983485246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7023452614489623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5516174964808926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2377794202829198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4764031165410136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.30718043941662, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1725422984645537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3866349596997103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7394387975119538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9275096308710309, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16154761042264237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.548968615270713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2625010616310215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47916701923600036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3993971330717994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24100086298066525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0132414614368004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7173958341563282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.767715200462012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7391791834460104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.356420224639328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0327323719721455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30077785269042157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0246387416385563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.476366095500545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7309720695074713, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0820588097369265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0256548869507993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3041430949111377, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.518904293799586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.858968593600327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3195526604656813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2324009174254167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6120151452592049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6022056623616057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3700144055083209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2046941299337766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9802774768566591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4919817598377596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.55403953013258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4501375424003338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2324009174254167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5397743665863506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40930264249126447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4570923639628792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4740043269287875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9343395902145533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5449700358952768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.44463895538329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20577737460637496, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5844309630577265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8668830137154535, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2280434496499204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.553856465775054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24888203392128205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.7912419679495475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.101607748303122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.573144184587655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.59758988643333, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0493526881222455, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4764031165410136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10568960252875237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.549548921817241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6309552775231277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4125431813279106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19197401261824168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2324009174254167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.631390608740628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3784123792085699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4575507740254472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2333944375809791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.032319110483603586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8444100210330654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2078569697162105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9642273285963683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13088713203908747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9614068615341511, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2980541028208505, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2477799466983654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.858968593600327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3195526604656813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2324009174254167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8649322696550661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.911131984885118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7837396844315039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3510752809388782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.816393726026926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6054259803202593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31406137680953805, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0276757281552804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.7085328245660385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7173958341563282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5229843756229376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6162989502512843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4886494834746715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5809624818671835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.498505275398601, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.162658394347838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7148484118254814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30077785269042157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2783672800690837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1370020855241338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9507967720960584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7449028865759664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9317213268496984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6328286460655419, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2477799466983654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.858968593600327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8988616789412824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4579187258671704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8649322696550661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3510752809388782, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.816393726026926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5513228713130849, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2426423584147686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6322339022054282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27773838113656185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9915427850046288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6162989502512843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2054100727417216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5449700358952768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.714772331021941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2538777011863784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49848155351971973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9519003263294067, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1319862164540573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1951173114868785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7530499537141342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3972976501892064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2331022459718166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28027393813800927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.003210588737572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6921583155973363, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30077785269042157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.896107971149247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6072321049733571, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7783933167474754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.409600448369139, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.825472950967748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3806529952207854, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2915074521631467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506563335138845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10985821355953573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5365691958572508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.944463587206603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2928614837699445, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8894742992327114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0827622568333356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4566926039895517, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9531248348958546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4002718043805649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.399639850536424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.483077315856207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6291136012184142, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.54574625420966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.312697196335155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.803580474057129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0024969774006594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10281522488382415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5287605800921629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.764574508110693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41353091841914424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6576745180014445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19720415306611971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5400389411466135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19617225323150955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1378259166895225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0497546229976082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7562295247767534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.49607338635119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.4900247786985825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8310826154208384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20923001150657988, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0524422677769465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.995082889602428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.392260740059721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0024969774006594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012163688819880836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5287605800921629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6761599966391678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41353091841914424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0450767449913356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7748446151695285, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.1719812610892433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5086909949188914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3214688734849469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0056250930692674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0497546229976082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16863728744826856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6381129904562446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3106150806324717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4468154305328278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.466767923354268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6761718921631694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.634301082670161, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0524422677769465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41434673440804426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0024969774006594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5370814034509731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6515044990874372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6208015215627583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9792327744967446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.797677918024097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33649673725141366, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5400389411466135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8811455970097137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.848345759565095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6302257336637913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07089460352804075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1031377476002167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3380269258772, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7477208635271944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1201499928240923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7251356954663377, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0524422677769465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0024969774006594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012163688819880836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.231969862931965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41353091841914424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6576745180014445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2361112851529104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7043834825510666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2004032592145366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.766063470467539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9284688182207526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2494966625638697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.55354281322705, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.998706478513396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3555847298452206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9284688182207526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.185998178401478, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.31219407596492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9284688182207526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.014245880059964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.053753767004566924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.689948826366223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9999110133440815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.992326938095789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4085121397475927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0819659054399713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0524422677769465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.402875845826697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9284688182207526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.012163688819880836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5287605800921629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.277731688543503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.305313492630141, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.677982734708175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5400389411466135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.910477158512362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.016347383369243795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3571543065209006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.443034700813928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8791520792280014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11226773923229369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6170914166923231, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3849846452695886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6587724673897026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1863153747963793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7180266915601845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7585780315786801, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9985250773128675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6188297076224438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.16471682455262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2756132725576124, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0524422677769465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.312697196335155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.803580474057129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.360314362278997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.045769771046046036, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8569619864085447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.277731688543503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41353091841914424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6576745180014445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3242535367252548, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.886649218605815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5400389411466135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7043834825510666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5833244027399525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0497546229976082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.375559820125128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5701613625840956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4762433333110049, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.2554705121890475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.149284213017568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5738011405821926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5635938170739105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6511608554315882, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7925345466801013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.233305570583725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.617200069694441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.766236426205187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.745298861750137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.79372656600077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1759471877280268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5661375230303594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.225995604677992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6865444356235026, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4474803869962947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.728639435831267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.463195159767424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.619367044897047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4542671870173187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.022214224203552457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21217993578284444, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1778872218048164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7043834825510666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5833244027399525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0497546229976082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.833000597109538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9477621662239804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9465652159229838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.043750410832839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22597402250629445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9737138064597564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05024904328538851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5647181920620605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6552918312495741, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1469620202243226, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5376203784469444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.603359546014714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.312697196335155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.803580474057129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6355437551275225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47116661711141306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.251017540128807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.277731688543503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1926049476049263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0758334157154494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6576745180014445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0056909508707017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.012493909354810928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.709226469328587, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5400389411466135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7043834825510666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.141060996557963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5833244027399525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9277529945288974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
species:
  - id: 168
    best_fitness: 10
    last_improved: 90
    created: 89
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9966, 9968, 9971]
    representative:
      id: 9814
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9019352813622978, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.268123796089978, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.9188205629554176, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.13399584008137527, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.35767889560415206, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.16682135429508843, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.2089862538420624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.700650798540362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.83003310003752, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5367443690691699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -4.268473866579221, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6928726146740707, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.03805486769105218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.831079383079535, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.171112980364181, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8771384893089995, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1423342330185744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.07424230592941553, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7986321175530489, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.07733068939467669, enabled: true}
  - id: 171
    best_fitness: 10
    last_improved: 96
    created: 93
    members: [9963, 9964, 9965, 9969, 9970, 9972, 9973, 9974, 9975, 9977, 9987]
    representative:
      id: 9894
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.487114239115509, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3370143469823113, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1182636810066019, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.146952334761087, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4627896150805244, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.743513010851321, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19754959032024688, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.976357522309687, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.43122910652493984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4946534109894762, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.816393726026926, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5181585768987371, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.39316426055459275, enabled: true}
  - id: 176
    best_fitness: 10
    last_improved: 96
    created: 95
    members: [9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9870
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.8007671336390825, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9297420882972354, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.946190646276611, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5574701878347599, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2525427330257547, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4742507342656628, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -5.076528851361208, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.02661643082018117, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.4410254451740014, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.584354622728691, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.33545209230346495, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6201939634979359, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2500321006330317, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5562827030901256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2122219647657495, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.5039240971071757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3570278062872287, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.3471627905337846, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5347839782611916, enabled: true}
  - id: 186
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9967]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3461015338130105, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4295121980873544, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.4650405162152174, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3063000479580216, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1325054431481412, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7802375972477695, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0149116516012704, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.1153723299601426, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.856031929974246, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.763950072218686, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7273260711810388, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5616241427672245, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6897803395156554, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5825322784954956, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9265774208462895, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.3459522504107166, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5912355772416382, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6352238625659452, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3206066665213112, enabled: true}
  - id: 187
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9976]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.1319862164540573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7491799243264503, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1951173114868785, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7530499537141342, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3972976501892064, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2331022459718166, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.4929318274676935, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.28027393813800927, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.003210588737572, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.719497377722667, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.6501845593093813, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6921583155973363, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.30077785269042157, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4519025637192864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.896107971149247, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6072321049733571, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7783933167474754, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.409600448369139, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.825472950967748, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3806529952207854, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2313141536227563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2128622223122323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23387892908729468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5689998026825622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4318083959989055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5786296883816662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44507508798524986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028631634647599213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7629440675921811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4777529204626384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6022768742547099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9288747865336359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5675172953826357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1903943726660664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0425321317147158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3510787501790777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4900142469020419, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2550094934306121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6866538743768407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.625082044313881, enabled: true}
history:
  - [0, 0.5600905011598978, 0.005910364707085705, 0.055753680619689217, 0, 76, 3, 6, 20, 0]
  - [1, 2.182703857259223, 0.11568243441456104, 0.3826949782634643, 0, 138, 3, 6, 20, 0]
  - [2, 4.506672385730355, 0.31919146938401194, 0.9294698842123781, 0, 217, 2, 6, 20, 0]
  - [3, 4.506672385730355, 0.2507155887740792, 0.8097661066700628, 0, 331, 3, 6, 20, 0]
  - [4, 7.310582276197691, 0.34501559165638845, 1.1605468906092167, 0, 402, 2, 6, 20, 0]
  - [5, 7.310582276197691, 0.14757522991153707, 0.8624572617220433, 0, 500, 3, 6, 20, 0]
  - [6, 7.310582276197691, 0.1941961480986548, 0.952465580138864, 0, 600, 4, 6, 20, 0]
  - [7, 7.310582276197691, 0.25539361823152773, 0.9657111280238978, 0, 716, 7, 6, 20, 0]
  - [8, 7.310582276197691, 0.38056035407621264, 1.1182778534193205, 0, 816, 4, 6, 20, 0]
  - [9, 7.310582276197691, 0.2997613400414116, 1.0302785397572927, 0, 925, 6, 6, 20, 0]
  - [10, 10, 0.502795384286624, 1.6550672172413752, 0, 1007, 7, 6, 20.01, 0.01]
  - [11, 10, 0.4107861552539404, 1.2868849682986176, 0, 1100, 5, 6, 20, 0]
  - [12, 10, 0.7853397462968766, 1.9895834487901707, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.4463832522458404, 1.3735181709470066, 0, 1300, 6, 6, 20, 0]
  - [14, 10, 0.6470035809480145, 1.8589228982020662, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 0.5968092500944975, 1.6875397211183005, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 0.9991740925549619, 1.9117105403044399, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 0.8718587194863571, 2.1817384751196713, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 0.8655679126466569, 1.9317504700472006, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.0840939011096686, 2.2943512021772916, 0, 1942, 6, 6, 20, 0]
  - [20, 10, 1.0089936479887855, 2.4577211875294513, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 1.210560978415393, 2.5419779148613513, 0, 2100, 4, 6, 20, 0]
  - [22, 10, 1.6761123725788238, 3.258984236465649, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.358643079998277, 2.8551100277005483, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.234964629432895, 2.7324654954198393, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.370859278917827, 2.9393739713669635, 0, 2500, 8, 6, 20, 0]
  - [26, 10, 1.5689101810298935, 2.966830383043068, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 1.5861474965704803, 2.9969609983308447, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.540672120012392, 3.0428790636639635, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 2.6881482295699897, 3.821171320656492, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 1.5994963744195385, 3.0360365137402914, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 1.436325647065038, 3.031789924274471, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.7426553683890307, 3.232986704527485, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 1.39477063571642, 2.96980785477139, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.116537579469394, 3.6854256784348896, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 2.637822350101093, 4.0273905797326846, 0, 3500, 8, 6, 20.01, 0.01]
  - [36, 10, 2.615770136809947, 4.191525711378813, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.8289723556882616, 3.4725098293851753, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.8737485890975012, 3.274603257339948, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.9422273345279462, 3.5510269193042685, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.1707820502229773, 3.7452127852254864, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 1.9677884940000672, 3.5395633803591995, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.71264509195751, 4.041875642810112, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 2.2466244574023144, 3.7839025138017934, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.3825440856463866, 3.8588227417714065, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 2.62119539612884, 3.8704893173734964, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 2.7382239376163433, 3.897423614022204, 0, 4600, 5, 6, 20, 0]
  - [47, 10, 2.5772087449726, 3.774808129899626, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 2.377883456106468, 3.869224007216365, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 2.6883131277978625, 3.7705677637352717, 0, 4900, 6, 6, 20, 0]
  - [50, 10, 1.9124824453168165, 3.4183849826606028, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 2.369221552843292, 3.636918787654187, 0, 5100, 7, 6, 20, 0]
  - [52, 10, 2.2794490190311696, 3.564746970288759, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.9127741442768715, 3.217748567520229, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.9599705598410904, 3.2577569107621667, 0, 5400, 4, 6, 20, 0]
  - [55, 10, 2.579550454279097, 3.6848212453782954, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.712402591961741, 3.3503112343111514, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 1.690354201437552, 3.1447060960746187, 0, 5700, 7, 6, 20, 0]
  - [58, 10, 1.883788307326926, 3.0433444141319015, 0, 5800, 6, 6, 20, 0]
  - [59, 10, 2.112597613290884, 3.1459661032164665, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.6606658902809457, 2.8510844495017706, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.8807921225317017, 3.4844986656494163, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 2.2504460849340457, 3.336839234991901, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.7594332692310488, 3.2748204346169003, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 2.3272373991846322, 3.6284836170608403, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.3413364803054275, 3.730865164966729, 0, 6500, 10, 6, 20, 0]
  - [66, 10, 2.2915935769789986, 3.6640580002224716, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 2.929733821001802, 3.852207596582499, 0, 6700, 8, 6, 20.01, 0.01]
  - [68, 10, 3.0045504342346465, 4.168324619313905, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.1603161531237327, 3.394555442693389, 0, 6900, 11, 6, 20, 0]
  - [70, 10, 3.0668701579582605, 3.962489119672652, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 2.7667575082835105, 4.148170301403939, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.7279694818027576, 4.008678363053442, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 2.838112104024244, 3.9405949720225295, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 2.8305671264042203, 4.081948712412634, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 2.849703089925392, 3.9907586212782546, 0, 7500, 9, 6, 20, 0]
  - [76, 10, 3.5207347428193363, 4.4194962110088785, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 3.017387789868479, 4.118762577914543, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 3.126276582620221, 4.067244266451547, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 2.375291319036962, 3.777901579882644, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 2.4227106396403717, 3.7224915378893324, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.2302033679351734, 3.60699109682276, 0, 8100, 6, 6, 20, 0]
  - [82, 10, 1.87738235192477, 3.170549838507558, 0, 8200, 4, 6, 20, 0]
  - [83, 10, 2.356531121987085, 3.6021115055578106, 0, 8300, 5, 6, 20, 0]
  - [84, 10, 2.865667133652577, 3.999638862591884, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 3.2104775772790024, 4.0876935372162055, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.224658309255667, 2.87658380153348, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.2539141466875925, 2.8733886768670933, 0, 8700, 12, 6, 20, 0]
  - [88, 10, 1.574592182649895, 3.0701859914872753, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 1.491990718613657, 2.771340685274685, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 1.2843198435777052, 2.764041923008346, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 2.772324874338501, 3.7248063521538963, 0, 9100, 6, 6, 20.01, 0.01]
  - [92, 10, 1.8328176784445491, 3.4712635443565536, 0, 9200, 4, 6, 20.01, 0.01]
  - [93, 10, 3.0275253689847075, 4.091145132779265, 0, 9300, 5, 6, 20, 0]
  - [94, 10, 2.933083875311729, 3.955099069291641, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.4668718684682704, 3.6759791390406686, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.7841617959657055, 3.9350788535040637, 0, 9609, 8, 6, 20, 0]
  - [97, 10, 2.52289972317419, 3.699448713004957, 0, 9711, 8, 6, 20, 0]
  - [98, 10, 2.434692807390454, 3.671722076864134, 0, 9814, 7, 6, 20, 0]
# checksum fnv1a64 2ff2e3321575edc9
