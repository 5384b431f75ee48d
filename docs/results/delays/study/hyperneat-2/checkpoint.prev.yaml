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

rng: 13274744079477574877 14387739269135212363 17458561321272711756 16980727825604977878 12007502670681206701 7762533604877780954 3599994957995931017 5519073504816669482 8252564435393177790 10559976116346734021 15660260238453620781 6295410737680210741 7496226755415682334 3172932699352840258 1315016378784647871 12344128521123037171 3566084676467270900 16125688681884088619 17158177574113781968 13185366367839018176 16642542266935438259 7683123964210121114 13662337635355692371 14850873158112436972 1800423613333517808 1782437170288880556 15646621058310792468 235509010815066801 12956185409013581361 9226756105547569663 13948582349655646362 5099908728286377342 12045584426076824197 5473478325382900201 17052151158695573717 16031034553444349772 5709076492892525559 3350301038266644731 1500938299288140732 6637661234454388118 5382999980524586668 10498326885334182520 14361135248602758027 13478278274123304317 13572481613152594788 8848358421533556952 11867365235598133127 8651376005786150401 7628265598574540440 733285712831879649 108172246807719344 198769732943309692 10273244748002442529 8948017930080177591 4041430953435469807 10041551840508005439 8592327791314836609 11577037710948701117 18028927471025213538 17342179393282017531 1464222109556068703 14602429966046754905 5409559462995192946 10691779879332354221 4306189423683512874 10742399998561091296 13945501974668720836 14594492373777504011 7190808725932952728 8077626850709614358 3344618426366876112 10056681238530309077 9739560600964632336 12739827478151995003 14786582342378644424 13012770917492027013 1424946293810451982 10801533845509185445 5036557629303922354 1017346337014378153 12419058322286029147 9135861760071671888 14294888956367175746 2428808803635549497 2550906744574131098 12922032381641805482 14332006304380725087 14486570602231028865 4509847553497932967 7522827840724146110 1416069688525150123 877126562268600014 2411362542038650614 6297874379816583152 7145112075114715998 3984195470626637137 16872054024066348528 4791314345672609897 15133530119069438669 4022950334903438091 2467308639165296990 3949628021193684715 2913395151900666843 3368993946810855655 15728225408865020053 1804430262459869256 5547249822179059706 12270127762528511920 17579890350492665052 18060167924645459634 5198611543524869666 4520548216888095196 6338948717477196435 5390697127057164162 13752643950755825164 1834112818750512031 5132326354165598318 7365546855979834078 5795385585978364985 13997326356943546975 17606877752729496577 7478924238561780270 5913169291241036495 16916037443614915240 7260299536880520868 8202077193483065179 3126277762517212730 15040565244648480299 14579790309419323658 9728454076229216223 15501467531695677016 12625273582034525976 17939385269959146608 3049399392644153333 12682919161562221308 11045431993228783167 3453257424013889770 1735733185088591159 1470902553474334229 10987092429341431965 13544615976901366537 16001380510409795901 15298701556518816683 12317333842854376595 6243058193748734754 17461108309368780354 13430044261433459508 12595652651036391325 13144223372619751474 58123624266150444 10428093115203406696 5749069901274687734 6928379399250215029 11329884489634854235 14908023819918511987 4641564620294466893 5196227393822383005 8209562094957535726 1873204498119340788 11432578808724464848 17593335080497597889 551084337695140606 4673914743061503847 550342468246006417 7613925413145275124 7709149034942907596 2450184375774106001 10200459087320015919 8078065832535688170 770683864789009390 6911723723932048220 17150497708827019872 16423424713549308981 13084971479393358393 16283701679376640329 4203251215569915856 8801390989857647139 4210596703076920554 4308137360941748007 15822472732545701957 7481141615726648772 14376025752369662854 13327001900836626222 17770760919211029733 15195915651829008802 18077826730167925557 2058394281260038505 13464813035473556019 14598784210177085082 3753956361267673024 6998438957960895092 13467591059917497960 9917554957100182153 7876524536273997758 11316402506544363799 7064364523813901361 3161335440551049845 11579121732240710557 15177765053851556725 15756994632830976183 8594802033778446711 4098205831285163941 65506077111791235 12062475566543391513 4399591985928301045 10890569079157545241 18426267549053142760 837768276908922389 15874473349515192582 8394227934313246260 1787384769571964175 2373894254392209596 7624624790753560392 13111481109802553191 12107565058732976770 7488162855128102025 2944773263972344504 2462688623405454714 17655682145474130308 13943016739087992491 13473499440016165359 7906177663584142150 18385810288024986507 14178578759378994337 10646631807832516401 8119431831885236144 17141739028498659398 10005621044718341844 4430874805820510820 11481630208690218126 868044904018301976 7912601327913940960 15168299996427918432 2536583437839837982 17739417917717738981 5971429670867530824 8864587336979770420 13990490563216138585 16954039328712230345 18444831420344887376 14851399817410281888 14480808577371877726 946515581472305586 2888785451592170465 13024845574325441498 527377537208206398 885399847832929706 3452224264105769304 6629140401743988990 13382168758215143296 16096532218473022146 13634432043020886721 10931329043837434034 5783418769669269464 10481120132848773676 16215417684076420947 4900057415162141073 8998450361317250255 13314462233956713480 2808250863875681373 13394795581077471613 8325404116461781814 13885455451250494058 6614793273210282676 7275415938904308593 11059319667429873781 7316779425787395131 8746316345422899147 7432855731409020932 14639947935996532079 6649546358068191023 14584575992194290143 1849508137471641327 4489126196871995952 1280942414661491901 11363673409266787432 8250597742229559634 13328405208466561157 17026742408599771245 10614818228206486710 3078169124524680843 17033651494559866967 5115607348481368071 9304671894161261670 15050917378138408345 7137238349909573030 6021345109253740577 18184487900236955642 16129685407444954085 17880141902306815833 13827332353811531057 15180806771851551067 10912306785109801605 13139861931370159846 689780804861178252 4728237839450498247 14948294809331145253 182403160041914990 2823205649942937344 7316708581723987831 4148488339702091503 2104690706929304266 11435062738772772606 1748243174654134131 993379744988143237 6208282459705137317 16621473578442992577 11889269535944082612 12434155864787372629 10434559422647330823 1084910869464964405 10788021290699043530 26
next_genome_id: 10000
next_species_id: 26
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[0, 6, 8], [1, 5, 10], [2, 5, 7], [2, 6, 9], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6788564900398031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1331180879692273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5419311606224886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7359494009783765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23996527954988156, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024334543584964008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633875129982266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.746678802478193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8469931712329852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0421982342580027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005058896837397742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5569108638409722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3439891215769443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5254638819889064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17841897295721032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12397834022715104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23127940173246525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6594163042569434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43794557495234687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810982761854772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7495589613134018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.384269479830861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238430350580386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4281881164979586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8838472067299841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7015453139108028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2840639916953014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0549783271527757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5295406751177334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4217791831861229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3944903726768259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635639719462191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7874290512994587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4173296251587624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3816135638397897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8468803550132542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2924554617839772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6282342097685559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7233016289427078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118524094278638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.276728752225463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2728647514072913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1380804272565891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5024100905799092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043199769779589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1331180879692273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5698719282115696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2009507933087895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8725978763201513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.158165745793504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19864166244964565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3375722365272018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026891574949731045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0709604236594115, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.709398461479603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.054928466821779875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4386035198670863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6747162244874937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7582038885451294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.463601039813033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6123383817284704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162569247220777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0133383721605869, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1111134067463284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.286075222586377, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8864025238261415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9289463051894475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08161028287368599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9756116101081524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4266011042737932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04740267771475859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.745202337514065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.558320337049262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9355041669458624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3588317457785306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8500161059814136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15943268512031938, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0045340766493007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3912282805148242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.900851145008611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.026942581465538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2694224200102595, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3618833104098265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.389802177235278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3486447609155243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1398348401452287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2127671144783876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5487956147986377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6270042557216957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8397687859826607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3679535820175505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8385845839003707, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0918709289983996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9463065588273051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4685145963746877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7460742807554368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1802466017905116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5448421142800044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.720778318787012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.827565292025772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.056460663998965654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.419599745278473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6129562019300706, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7024242683312191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9633492259337053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913657854234041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162569247220777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0770416282092006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2127671144783876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6762116952759938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.819403958211603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1930128899340247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7626227848929067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3705993114932887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.018991480277685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9669045978428596, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5237851925906469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7263453228896882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07898904878707247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238430350580386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8692424696561755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6563785852471764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.465167533625598, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5511803202817589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3990543857231197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7063587171535944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.725327837001743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39746253854990177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4685145963746877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.193643100886135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29493894498247153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4656500273995559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0000217710331674, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9463065588273051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9905235323192718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9385567899309903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7701730634014654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5448421142800044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13321075456098325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2683926048617873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5536520836873156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19378092853092144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.915706724557928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9694994573063923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4480623333824606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45428777116108415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7111392998180994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9669045978428596, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.192695441915263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5487956147986377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3210900795431486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5448421142800044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5598174731030344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6661799015889664, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9763823078312974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7075855811555642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3730852956255066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.335681013307548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49365104462791654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5279773143116185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6122199702811024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2161616450203584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13055887205216643, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.69633464250686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.070044279489717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6301451089418062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6076639020142929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9669045978428596, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8839893679117092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3234837587464696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1506846061731912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.193643100886135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26859141874332987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.463601039813033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8864025238261415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3577309495413445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3375722365272018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0041635744763928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.709398461479603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2683926048617873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.158165745793504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3439532655109812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9694994573063923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10232756355838724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.463601039813033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9182194855648638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0591517383173914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8397687859826607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.097249592504365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4419045753723623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43062895363026554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9762395371260102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8935416401797442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1006721713215166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6357978035842504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9252686894299682, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3037831114314746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0770416282092006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.158165745793504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.193643100886135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8441467270539185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1844786249726484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1398348401452287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2127671144783876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16431484084130887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913657854234041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1398348401452287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2127671144783876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1398348401452287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.709398461479603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5573892523078794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.276728752225463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8927046972331805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14329044783682077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4173296251587624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5924241041478797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6033002356339248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045850096470833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1553084544993741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36147502627296324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3914893834489692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3210900795431486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7853926134384361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2592175452880854, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8387007041685479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0635581577964752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5835093410627643, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0007299544591717888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5018935528573678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0635581577964752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9763823078312974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7272987101441447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6649812440607832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162569247220777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3763877468631291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6051122724765722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.659111318975378, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7732904423535694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4685145963746877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.193643100886135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5608121985518327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.040046519024742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.463601039813033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6157127663481714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.493012026190706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24118907740589401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.13017462330738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1300354015649763, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23220572682830476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.056460663998965654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8456510124189823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6876202153450806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3433266805726251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9669045978428596, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5487956147986377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7885477551011033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3912282805148242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.900851145008611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6973764557957725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6661799015889664, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3265707949251113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1435217379073328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.132793825269603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3439891215769443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9463065588273051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0928562050380803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4004901125150626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6582047891106089, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05532164618632319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6115217572628504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1930128899340247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913657854234041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4104586390738529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8094338757576445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2341385361019712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2683926048617873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9694994573063923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5990716254453348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11318626497046602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9182194855648638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3323679408239276, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33408947475493994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.099045197805256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9289463051894475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5993404866243746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41249091685609257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0591517383173914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8864025238261415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4457399654708967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1477877896728308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1313688549704649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34714125603290236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.137909814727649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4147652792549548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28570735398367564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9580490222421016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6006120735452286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1553084544993741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7919022690672706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5530346930250114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1670247008280508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.016926041881185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1362779430688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39372449168584334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.775299036305017, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3351841034741986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6692761258909512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3439891215769443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.264671387560846, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5815605170840308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5018935528573678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.657148953538744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4332045396045372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1300354015649763, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.05844262339174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4136804406472643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162569247220777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1398348401452287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.193928532212342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4575759415285583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4901395866787939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8277378908127601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28357314285221885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.493012026190706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.904790901309818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20157789974069318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.493012026190706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8893603040354303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5648439827558418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.295468865812732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0635581577964752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40438159677826413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1300354015649763, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9400710347010945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8753544773804134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4056257228385495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4954453976742883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.467336923034517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5018935528573678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5666132019401571, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0635581577964752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.384269479830861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6849473031226492, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33408947475493994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.493012026190706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5018935528573678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2672659974076088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2698373221545687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9108325940028841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8088100456090943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1300354015649763, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44954053458174414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.035362621938812566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37998937358239027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1718760043617678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5040113870439185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.463601039813033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8468803550132542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4481238048239571, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9497299020060007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6702147010524174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188408922566247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6621489761288093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.045850096470833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8076713081382387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.503712120882597, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7917324393586278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3774074901181494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04112981159565001, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.384269479830861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1573517252259347, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9400710347010945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.044745605147617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.745202337514065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22249946467130416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8864025238261415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.276728752225463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3375722365272018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2518508883930338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9913657854234041, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0001459762030020656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06962727351427433, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9400710347010945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2712052418239172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0272336350497158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7853926134384361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3679535820175505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9572922639139727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.165918752397074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6661799015889664, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6663286456839873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38168245385769906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13037641627295704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8719359396564826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1737733566580077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8279173454485395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1219505342061005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3162569247220777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0770416282092006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46773988812735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9463065588273051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5448421142800044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238430350580386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8692424696561755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.957793811096955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8391418554758002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8864025238261415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9289463051894475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8178791705221679, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33357716124188713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0777740866368044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8397687859826607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2615547022658684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6374043948162325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22046955984576194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3375722365272018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0777740866368044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16611888030921207, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9771492124578998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0635581577964752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1300354015649763, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8692424696561755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.042878607034045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9451944972180173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9778681127462386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8495224731118829, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6167092622804113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.629061613775605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9182194855648638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9669045978428596, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024334543584964008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200984178226171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6367796983813958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06985993440068788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8184210722659042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20618308100311683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8982859941529032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32469301706527065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2709361408870934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.390155365482648, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13828110211698746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1930128899340247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27379007535996164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07980972398665354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.384269479830861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.730056048737508, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7546568478730582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9463065588273051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4943485268779646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3659548115939857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5448421142800044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6741906373600715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2683926048617873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6944922788984684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40994313040140085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10971977210290917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45428777116108415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9182194855648638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9674695317930342, enabled: true}
species:
  - id: 0
    best_fitness: 0.46101780219206223
    last_improved: 23
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9866
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.012485049696533, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5662908241634309, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9160517680123349, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6914018156696184, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2325838106311799, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.10849905076833621, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2615057080408002, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
champion:
  fitness: 0.46101780219206223
  generation: 23
  genome:
    id: 2368
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
history:
  - [0, 2.558797384949664e-94, 2.5587973849496636e-96, 2.5459712521261805e-95, 0, 39, 1, 6, 10, 0]
  - [1, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233518e-34, 0, 158, 1, 6, 10, 0]
  - [2, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 200, 1, 6, 10, 0]
  - [3, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 300, 1, 6, 10, 0]
  - [4, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 400, 1, 6, 10, 0]
  - [5, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 500, 1, 6, 10, 0]
  - [6, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 600, 2, 6, 10, 0]
  - [7, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 700, 1, 6, 10, 0]
  - [8, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 800, 1, 6, 10, 0]
  - [9, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 900, 1, 6, 10, 0]
  - [10, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1000, 1, 6, 10, 0]
  - [11, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1100, 1, 6, 10, 0]
  - [12, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1200, 1, 6, 10, 0]
  - [13, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1300, 1, 6, 10, 0]
  - [14, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1400, 1, 6, 10, 0]
  - [15, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1500, 1, 6, 10, 0]
  - [16, 3.3000290132060385e-22, 3.3000290132469118e-24, 3.2834874102269553e-23, 0, 1678, 1, 6, 10, 0]
  - [17, 3.3000290132060385e-22, 3.3000290132060384e-24, 3.2834874102273573e-23, 0, 1700, 1, 6, 10, 0]
  - [18, 2.427230033640115e-15, 2.4272303636430163e-17, 2.415063387123163e-16, 0, 1866, 1, 6, 10, 0]
  - [19, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 1900, 1, 6, 10, 0]
  - [20, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2000, 1, 6, 10, 0]
  - [21, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2100, 1, 6, 10, 0]
  - [22, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 0.46101780219206223, 0.004610178021920647, 0.045870692146360685, 0, 2368, 1, 6, 10, 0]
  - [24, 0.46101780219206223, 0.0046102867069905875, 0.04587068123584596, 0, 2400, 2, 6, 10, 0]
  - [25, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2500, 1, 6, 10, 0]
  - [26, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2600, 1, 6, 10, 0]
  - [27, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2700, 1, 6, 10, 0]
  - [28, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2800, 1, 6, 10, 0]
  - [29, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2900, 1, 6, 10, 0]
  - [30, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3000, 1, 6, 10, 0]
  - [31, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3100, 2, 6, 10, 0]
  - [32, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3200, 2, 6, 10, 0]
  - [33, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3300, 3, 6, 10.01, 0.01]
  - [34, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3400, 1, 6, 10, 0]
  - [35, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3600, 1, 6, 10, 0]
  - [37, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3700, 1, 6, 10, 0]
  - [38, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3800, 2, 6, 10, 0]
  - [39, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3900, 2, 6, 10, 0]
  - [40, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4000, 1, 6, 10, 0]
  - [41, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4100, 1, 6, 10, 0]
  - [42, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4200, 1, 6, 10, 0]
  - [43, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4300, 1, 6, 10, 0]
  - [44, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4400, 2, 6, 10, 0]
  - [45, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4500, 2, 6, 10, 0]
  - [46, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4600, 2, 6, 10, 0]
  - [47, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4700, 1, 6, 10, 0]
  - [48, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4800, 1, 6, 10, 0]
  - [49, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4900, 1, 6, 10, 0]
  - [50, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5000, 1, 6, 10, 0]
  - [51, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5100, 1, 6, 10, 0]
  - [52, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5200, 1, 6, 10.01, 0.01]
  - [53, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5300, 1, 6, 10, 0]
  - [54, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5400, 1, 6, 10, 0]
  - [55, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5500, 2, 6, 10, 0]
  - [56, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5600, 1, 6, 10, 0]
  - [57, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5700, 2, 6, 10, 0]
  - [58, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5800, 2, 6, 10, 0]
  - [59, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5900, 2, 6, 10, 0]
  - [60, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6000, 1, 6, 10, 0]
  - [61, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6100, 1, 6, 10, 0]
  - [62, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6200, 2, 6, 10, 0]
  - [63, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6300, 2, 6, 10, 0]
  - [64, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6400, 1, 6, 10, 0]
  - [65, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6500, 2, 6, 10.01, 0.01]
  - [66, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6600, 1, 6, 10, 0]
  - [67, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6700, 2, 6, 10, 0]
  - [68, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6800, 3, 6, 10, 0]
  - [69, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6900, 3, 6, 10, 0]
  - [70, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7000, 4, 6, 10, 0]
  - [71, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7100, 3, 6, 10.01, 0.01]
  - [72, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7200, 2, 6, 10, 0]
  - [73, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7300, 2, 6, 10, 0]
  - [74, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7400, 2, 6, 10, 0]
  - [75, 0.46101780219206223, 0.009220356043841244, 0.06454249230688888, 0, 7500, 1, 6, 10, 0]
  - [76, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7600, 1, 6, 10, 0]
  - [77, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7700, 2, 6, 10, 0]
  - [78, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7800, 1, 6, 10, 0]
  - [79, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7900, 2, 6, 10, 0]
  - [80, 0.46101780219206223, 0.004610187576373106, 0.045870691186200484, 0, 8000, 2, 6, 10, 0]
  - [81, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8100, 2, 6, 10, 0]
  - [82, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8200, 1, 6, 10, 0]
  - [83, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8300, 2, 6, 10, 0]
  - [84, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8400, 1, 6, 10, 0]
  - [85, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8500, 2, 6, 10, 0]
  - [86, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8600, 1, 6, 10, 0]
  - [87, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8700, 2, 6, 10, 0]
  - [88, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8800, 3, 6, 10, 0]
  - [89, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8900, 1, 6, 10, 0]
  - [90, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9000, 2, 6, 10, 0]
  - [91, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9100, 1, 6, 10, 0]
  - [92, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9200, 1, 6, 10, 0]
  - [93, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9300, 1, 6, 10, 0]
  - [94, 0.46101780219206223, 0.004610178047428775, 0.04587069214379714, 0, 9400, 1, 6, 10, 0]
  - [95, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9500, 1, 6, 10, 0]
  - [96, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9600, 1, 6, 10, 0]
  - [97, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9700, 1, 6, 10, 0]
  - [98, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 66cbd45395203ffa
