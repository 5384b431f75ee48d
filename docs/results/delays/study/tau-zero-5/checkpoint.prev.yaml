taugait_checkpoint: 1
generation: 57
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

rng: 1730110179671876502 16016136222462825804 17869189693168023943 12071832628093909162 11384140712598916723 7725022984060406799 17052944638652113638 2749452101807990278 415835666910668236 12985683364754015321 17333774851643154282 13646447339654932350 13434690474898496671 6726979284581671681 4079818806108147241 17450662071070681316 9616095858922282756 4756260830786208862 15901814947238593887 16901173468363791900 4115024552356678649 17178748842922678343 6418670382919410680 4154707760683714030 1930225032173788571 12849034416616080426 10401214493505684448 3010578010230661325 8226739902324201129 6941455924289999393 12346175418655232389 14984361144268479910 12537205528454160492 666403848162107637 2960087701663161657 11145574233512941167 8239615146234966581 7459715716357638169 15081641898899141176 7594112490183785962 12644153491366923250 749142722604116153 17307121091075587315 2904839650975939298 259487246591917049 12574246714267359721 3073694858869418515 6969862210524731504 572481137733111083 11998607062803480745 7624187953364914033 2805143105288036715 14909886075618087022 6156590985557208197 12899631477087966 2057709929629565063 8579428967520145229 1753002083680237794 15904952458792647797 9162286350486946822 2986017414511850225 11918716051217681699 923417249975653356 11634364938203680456 4207336377802548657 7684788097841802503 5035205853501681217 4959042443243495944 14984237370281944351 16662803406810148512 4836852530825011254 16589875035790704407 11367476073114328339 995135723870458286 1493631856172622337 8565892781473989202 11966250158849345103 570669523727884847 15143961589553028088 4043103873235641891 15220984426885645359 11640956856169060560 7277969260404220120 6120313547903114084 2379591388118807338 14470817821569986303 7012164529293918168 2645683967527384416 14006010468353910418 7757049218322532905 10901996055965398432 4878225374188780344 12288680095106308380 8137140117308047474 4442338742157233898 16967821232054842037 7789491653310598577 9573475829666141379 7546964664087126276 10553486889603146618 16980299000258873567 16370172411602247391 9848781254966005913 3456565957508484853 9826944112839119089 4613711536276342643 8179932639463779787 10798015565159009821 13505907240717374135 14093085458597099935 6350385846296766598 4390375124453510318 16792074667149776962 13680409349157001628 16277347112111945497 6495980147259006342 271032436947089503 12596682836834784336 502756474991309589 9096694725360161990 13028509544113845082 11495250162062369252 12576619191184072298 15947904632011933010 17009456975645968708 10835922496841895400 873358751499058984 9573915533588963956 8070867158966439727 14327179651863432702 4621860646043532651 11509824566286265356 10868648665295084248 1269259847502276341 13070024160337026987 933865899113216302 10409569937181278707 14751373685143938286 17263076008367076322 15144752524457895532 7647033886171995359 10427298628028520868 14493609608967243265 5030094815561059040 17768298721654721127 18046262497730335325 12616473282927109422 9707720380780343751 2687615791290535236 12907128739887050940 14254159629999735921 10991334873241330263 11362521083305373530 8390297711431812606 7328851718189084311 11677265341527081349 14417605290306261212 6744506253385101574 6901399243010970146 3221604032732061256 15533440240728199986 12687165953934142719 6699785158541721699 11815279072331116902 16928821281077676252 16762343387391136526 15420627843073760394 5153033868514372028 11405696738506254541 11878324933058789370 12049318059699323279 18274425758776850494 5388967467945270847 5961057744229294112 7920623049186709836 10503353483169089840 328166826522337611 7525771382155176268 8496475391527321557 14620304539013528226 7722838319073233288 10283505824592183822 15856801143277668213 14582680326249612335 3941908495753800998 16337158838768411698 2051641619791276447 15975772001817819019 3394870672069452359 14685849251299332048 13225211057090955197 4713521299794519575 12533538667197279308 6472305694504367737 10547223123405776863 8860613567249608503 12474363704488270399 18211757464464815717 13149732154499684109 12278031758289441669 8668740129537561412 14439000931220720700 15973333314577769345 489730295738898450 6289668988351839055 10103370857260221341 779931102340199567 17021589281510685443 10904710448787534495 15158548288483217271 7630226379374254381 1100790150440578818 12655363182453842755 8782064311470159447 14028311697232303259 9396853364151649549 16969845141941823756 16089159111513538784 4120207092287324562 1027064694585819071 1933760638336899787 2411115540545405426 743342761566025021 10302553981390987818 17919364128005342006 10557180549933292904 5545448623521266241 7130953360442323385 3274679978211872782 9134786625835090830 5117666133576396513 18324162924434196773 3359977094887672759 13529151771335127825 16640264928647693393 15121237541497909523 6670515261811957180 10330396656736548812 17356175664112542956 9253197359174866101 6273213349835512003 3010333095801446829 16714138167680724095 17030634487624194291 18186122652349336451 17248531087655845823 8415657313601967761 9557256143548007100 4298840031106759618 14713161740350751847 7213870254569493453 1780004330446583030 17110671865122518338 2032427608457811606 12256216427616411264 16194097995789721145 5618724454757912317 6263129957040874110 13916570087777206501 6719207237585265268 12839201890205084797 1290427282812437128 14139031668580836875 14686411899570795941 14930294803090569033 285494997403027040 17593959759383624863 17838205535099253954 579789089650953877 7914382177320076397 4122645168450329776 1829678776095910665 7460206517612523898 16408019848419620747 14021390410206143336 16991369742398730784 11745727240988569085 17312545304572435108 6669838991988365022 13358687034882849520 14021108710301127274 12088234269129632012 18063744207011865221 15743753639001005185 10124062796703653722 5719481679659720091 8797726736848108340 1096382237118369237 2028854148400286236 12840755779560825739 4594491809220349729 11931515676177971466 14470955182043394342 17384982421416218194 15797995237588246394 8960815217618531763 4436412562470595497 9977122820989943814 4262049996697453244 16333246149536284198 8292290490253779670 2455578101121768103 496624726336811820 11439298702203129789 7933282990640982279 11320148723125822925 1078507603840180921 16574832137402188859 5559020562994585414 7778754203578739547 2498519534086645453 16479811358039429198 41
next_genome_id: 5800
next_species_id: 98
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 8, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27]]
  splits: [[0, 8, 10], [1, 8, 11], [2, 7, 12], [4, 8, 9]]
genomes:
  - id: 5700
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5701
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5157717569010194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0936796106839233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49309799179326325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1733734068828823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5138009618473136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42411895447407544, enabled: true}
  - id: 5702
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1950501027005926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.540067245666987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7945871738382996, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4712344798436936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.185326106007905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04912219679726748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6721305483314144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12100469046916607, enabled: true}
  - id: 5703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.804333557441589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3052870457240155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3337011848080225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5786011190265552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0295948833092878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4351369876108897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.009784592429527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5532924694668185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.617228823601382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18872550760742035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5704
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352874923018239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5580171827031667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.892167073028128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05538797332185852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7658305004999899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34738404441505694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1851486370865292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4699920841523322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5902972403704556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.761647473132947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5374237247625473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.01657684361415368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1275095127268904, enabled: true}
  - id: 5705
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01687784812605453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8374237249147507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6891543983833855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5808719771225966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2046231145498061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0864191805031271, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2422894896524552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7265319723922434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5755488852330108, enabled: true}
  - id: 5706
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3996403109874954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2690568141751806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.130634277279709, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5607585592651034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1422887255321215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5319898480685648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1035703584486545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5707
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293678220817863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7792254803233878, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22401172102446743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5034139105084977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0979937859223523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5708
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19765320541568482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1563865925384296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056621751570056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656150091605065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.410776307954439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5411957521685558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.009456879261077467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8142156748123133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0697510783150705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.156122355501917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9497774000595498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2572869771950779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1153288735696374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.540067245666987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010900551102273837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0263057664058461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1506100440415346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4712344798436936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1716428989512424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6655660038233238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2534715805580344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39296894154041156, enabled: true}
  - id: 5710
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7040409606387503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3140176666130394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.205779037167336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5351617524473999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1045028067130573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5711
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352874923018239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.735844763066998, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5069838698793352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5288345548548299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09031576600413976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.403648742320552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5816827910701597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.22338173669986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10793136312327259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9736144472107537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3958698188821907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.167788599891961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6064452349225595, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.983214145513405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5956335516296495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9592786395724117, enabled: true}
  - id: 5712
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09813968137063458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1282746584899366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.082876901737289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6609678462416833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8012140068653512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5713
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19450634346438217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751233913475248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.892167073028128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2356455672895776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5546840380359326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3796200933669438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9831502446986344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22800436293621584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.804124975397295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6576123178441728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.761647473132947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5374237247625473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.727519581247079, enabled: true}
  - id: 5714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21095046992579303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8269278673712668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5919429543817107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4401297950279183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2025903918841718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5351617524473999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4363288183791675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29281708803695033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.685618427956423, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5715
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5706027256912041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3120032397538519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8769107379559951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28836122178207324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7585859721176007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07977369619591368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0347701261594886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7557253896883802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1451231562541584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.097464644416101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5716
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48490076317324377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4183735396730142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1235762617099763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5889278432907123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25064951892914356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1111923316246508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5717
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751233913475248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3717518472856596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1680865816220961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1116024076539577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6488200352179307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.73778558262152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22800436293621584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5395094452855745, enabled: true}
  - id: 5718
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9299695909241625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48490076317324377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5132912598166914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7345459550037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5011507148362833, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8708116590960874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5719
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10188430554759487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.63808762808376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5263510513483493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6191886060977165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.662916709826567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490158457510104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4981861023368306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1466869115811787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.923370016709899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4659257766294633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6962467969551919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8881533623797657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21329449618801932, enabled: true}
  - id: 5720
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.205337696611781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07330027412170168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33223371523890766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08853904157458437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5351617524473999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5721
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9385726509319072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6891939776004157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32983632097062177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7117422443720508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9161076242778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.354685113062417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8063266257692159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.029419908312657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7878267413368905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.009512491645993576, enabled: true}
  - id: 5722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6022293926712696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0887670434883058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8601973967349243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5289620230195244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9362304165109081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.952947820984433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5723
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3180411962423777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4183735396730142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11981437672784312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3778989304744023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3433507631332505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12802232208545627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5724
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3570165035833215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08804568453683542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2677694777950146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007056959828699361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5725
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2532340945423202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056621751570056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8456341722623516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7280585162533173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5580180963780805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20552313305846093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9784925488503597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5368932222275931, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.207083041334743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3317744448457968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5726
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1153288735696374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0031199430147892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.540067245666987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32595481329757997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8153685483816112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2529837557545283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5919426939657697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8194444423005676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06540624175344256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.107111851838436, enabled: true}
  - id: 5727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751233913475248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15577774157098218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.267265172383934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5436377014820253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3796200933669438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5351617524473999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2886380549203435, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.323484620447514, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5728
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.225866475411772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.042196477508217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0381622651979526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7519341029227575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.232273105626101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6190382415494917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2876229437355913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42411895447407544, enabled: true}
  - id: 5729
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1044608483015909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9385726509319072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.92124795989845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043011998680755614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010900551102273837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0069460334191533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1506100440415346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11098057874778822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.185326106007905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6655660038233238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.011339526213675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0270323686207439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5730
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.362398032581381, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8575116912393086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7787911876181682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42995719586551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46963928337826255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42462053057468013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5731
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0533438632696641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9223849904226366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5132912598166914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8021425725861353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16798761936158257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.663209019491886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21802679856071328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5732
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9619143961056882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7283405044612732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293678220817863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3619883633579424, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3748298256602507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22966361038510572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6183379339201305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.442367677471069, enabled: true}
  - id: 5733
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1337860590028375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.335579889281287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19723741541256024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2468545432787207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5919426939657697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7878267413368905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.006309518628215938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1274525296023212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3643148657678503, enabled: true}
  - id: 5734
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0472525294545438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.69449583802333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20341939163317835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293678220817863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1291162274339947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8445317250779798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.150918121092935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8522722656363837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7557253896883802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3083894202009452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5441986743982689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.210686312269508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.689720871022107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40971181814363056, enabled: true}
  - id: 5735
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4569528433522751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3278210248184958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18950573207627355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.658681085795223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6489362500598023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3299279425403701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6679356908903985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5736
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.804333557441589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14209822396593275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3337011848080225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.750618073884088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8902555464947979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.185326106007905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47471917025007965, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7530033208910725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6911764310549744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0572476714197534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12100469046916607, enabled: true}
  - id: 5737
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6617495604298422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4293678220817863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.446126928238042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7557253896883802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5431177691899354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6183379339201305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07413092692088183, enabled: true}
  - id: 5738
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5206747689742393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4687162808449008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30612835205797945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0204680224042035, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2830187964506399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7473299001996763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3685914282622686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42411895447407544, enabled: true}
  - id: 5739
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4432285897556542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22073313595230948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.565095547843225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6324568223951441, enabled: true}
  - id: 5740
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10901537093350233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8097236936498593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48490076317324377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3337011848080225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5132912598166914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4351369876108897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6653412549522241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6069909237905242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6881036508610763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8708116590960874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41347683375775884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5741
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6891939776004157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3600875542060187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1308651723412293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7117422443720508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40849008052518965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7527796090996084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3376164688300275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783170288153877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5926248670486702, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5742
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32510362064733245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2025292734430293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36472313452161065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4183735396730142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8331050926709904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17502707781529447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19744396466597025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4674407580342472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3017634616658138, enabled: true}
  - id: 5743
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.814963041315373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8852624607095723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8308364509669423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6471989570337904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2532702918688247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6126880055537093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08529526807860885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5580180963780805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47597827516141117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8142156748123133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0697510783150705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7230200398606101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6815937501213731, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.719462880720782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5744
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1282746584899366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5661051059493306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3378067565442994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7376741028388683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.317312217777368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22800436293621584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2592003633508262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.057198048577580846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5745
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10188430554759487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.63808762808376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.615437045909836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6191886060977165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4490158457510104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4981861023368306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.211683753001573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4659257766294633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6962467969551919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8881533623797657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3779922045822022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21329449618801932, enabled: true}
  - id: 5746
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1044608483015909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6891939776004157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.584246612108078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.471640030473354, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42924051988099243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01481001779661728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4770788373019852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5919426939657697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6862584987289181, enabled: true}
  - id: 5747
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3276218979825197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2822936396371243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8400474019958111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8039824494291159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3476576999754817, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3123959748080598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1044608483015909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9385726509319072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8227651347257057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32983632097062177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14455216080667932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9161076242778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7902858099753463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.835965664315278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5339435436572719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7878267413368905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2704823285446818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.989452357935844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.98655022803627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5749
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1153288735696374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.540067245666987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1308651723412293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7117422443720508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635838852408235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4712344798436936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.45781672444221155, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6655660038233238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0338874519417795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2534715805580344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8151603491245364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20857914199875394, enabled: true}
  - id: 5750
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.863921774486807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.225866475411772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.770917898345507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28185809062863254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25574753210135703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0381622651979526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.33109582754851, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34254033304731624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7557253896883802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5138009618473136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5769529908857904, enabled: true}
  - id: 5751
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.898091991712579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8867422143786232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7412237179632185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5752
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9765793635025393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858913475407058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1308651723412293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7117422443720508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358844214560876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2301957038268787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2288302075694133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5753
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.053708932562439846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9888742193181863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48490076317324377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5132912598166914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8923116042397539, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.493299946953034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8708116590960874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29688725627598633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1282746584899366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5516458353265221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5263510513483493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04628642814804412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4981861023368306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1466869115811787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3379297499783362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8156804402455862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9394434617327596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5920861911187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7773459457914722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21329449618801932, enabled: true}
  - id: 5755
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.225866475411772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28185809062863254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9404867163635074, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0381622651979526, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9740292108976096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1733734068828823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.65299369432028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42411895447407544, enabled: true}
  - id: 5756
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7193578777357623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8153823866934145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07414785044638751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.739247903676018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.081483846500861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39088725717529443, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8276394677471535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7399398463262482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1216760098984673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8671970933358786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6438551590538577, enabled: true}
  - id: 5757
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.514203402372148, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6417424250912864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056621751570056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32983632097062177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9161076242778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3368774282090349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8063266257692159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5426415662109445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4460422040772551, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8477096772671967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21235178933834975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22191697211563977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.698321572559426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5988044656518979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5758
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.335579889281287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07280574614027802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4876489984134933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3677348980178446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5103896858159138, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0377718817948003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5759
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3457865323803584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0720021458359614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4247627176051978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.486167948835867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2592003633508262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5715833679896044, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2876229437355913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5760
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352874923018239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.892167073028128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7737276001325247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9671385778943248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7557253896883802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5310422054574876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39364896334847327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.434871423688961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2975889564784882, enabled: true}
  - id: 5761
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19765320541568482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7041491694089048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056621751570056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5597297288944167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08529526807860885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6506005469850855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9034829559186515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6855651654985673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0697510783150705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29178455177569557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3167537747135956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5762
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751233913475248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.225866475411772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5600293588852311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28185809062863254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1116024076539577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3796200933669438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.42793111905798736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8929940524046458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2754254703261187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8541021982313057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42411895447407544, enabled: true}
  - id: 5763
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1282746584899366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5661051059493306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.713764888384289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5888401052044836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.486167948835867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3174375147352921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4803435479299745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.002598666979276465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8667793019940655, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8660996272820597, enabled: true}
  - id: 5764
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2801697060653903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5069838698793352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0693808653282611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6883449773502996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27162229548762706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5788979840986603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32315995410285925, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4441220448878616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7118564574601755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05249821867332549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9592786395724117, enabled: true}
  - id: 5765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4995919818939882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.916656505270371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3746112892369553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9340014350084889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.434361650967464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4925241256676783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1416522968710965, enabled: true}
  - id: 5766
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0827883735872183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.63808762808376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2362314584366465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6191886060977165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4402815121642063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5318806661706956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1466869115811787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4659257766294633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6962467969551919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8881533623797657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3924432494700252, enabled: true}
  - id: 5767
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1116024076539577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44568598021304595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5768
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7826075125049667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1502052489222996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6406838107003823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.320662860495991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.391277329092645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5580180963780805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47597827516141117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08333899040872061, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4392383791242889, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7230200398606101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7938112005106048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5769
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19765320541568482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03033111423487478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.033143808847501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5731026081312933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5580180963780805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7513045118475232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1316335303304514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47597827516141117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8142156748123133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0697510783150705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8962291782220342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24910164780436395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3559507115251902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14480886065476484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4435117755690855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5770
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9282067591058882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352874923018239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.892167073028128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1311854606178927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28185809062863254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3505548876596263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1728103338839944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9110030148975905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1733734068828823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5374237247625473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6965603555152595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5771
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1153288735696374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0394137465251303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7809456503441612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5132912598166914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0337785969798428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2534715805580344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8708116590960874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12100469046916607, enabled: true}
  - id: 5772
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02726096598016453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18719779597787772, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9776739418155396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14365860217107596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.310617326782826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5351617524473999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07519118136167746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5105491642868972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18733363619171334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.119345115323937, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5773
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1793109984290107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1751598197473796, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5650628289611828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7279677981112991, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6190382415494917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5774
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30411807691049336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0373435846143326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3083860743320758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8024842904357437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7844338434757782, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4365178638200442, enabled: true}
  - id: 5775
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6142305401297382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.751233913475248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5056621751570056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.436275029537708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5247837482662085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1134820678301742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3796200933669438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4889630241453442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7878267413368905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5403139472174134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0136043985419496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20144971784190469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.151251603382871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4137945884576508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9292689305381097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5812531056015556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1489282842182211, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.725701922884256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0295474507449627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.042811065825502204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6291265071938843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2005895855122546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7451823851146662, enabled: true}
  - id: 5777
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8754256697237164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2291033906980287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6286187203598445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36295545014516806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5778
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.804333557441589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.271739030143189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358844214560876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05934792338242817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4351369876108897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4071020042209916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4845495763353573, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3270361830450719, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0138091868650037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19198478964736332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0572476714197534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9925064675228863, enabled: true}
  - id: 5779
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20940227441141152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8123531689310093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4558597189864916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2876229437355913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5780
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.141803032131627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1963560878407395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1757223422427678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.534495061643341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4289747022348763, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.591009843835015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5770206558865294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.493299946953034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5272581122627816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5781
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10085400734264113, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.421304001867445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9442779729143671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3991724497525964, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13603658144734698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771531105598009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.504937264047481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4551470305594047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.034166925600249615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7990453316632069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3567435484523054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5782
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28903897439092147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9385726509319072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.504011752439771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32983632097062177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6849156653852599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9161076242778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18692301070233763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47321727362686894, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8063266257692159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5919426939657697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6361253885707006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15061662280802113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5783
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07806541053056293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2515906441569429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7508921914327407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1959704986877713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2385095092774707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7295020630599905, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6472558706574024, enabled: true}
  - id: 5784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.335579889281287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7756738461656956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10793310915986903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23860382536638522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.550044574407726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4028050475650882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0321338492207024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.826501301106343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.761647473132947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9658232980854189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.460515983581774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5785
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08837089376277815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3128197196445566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9639453217912295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.225866475411772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7372063347954174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7256203323090444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3909296920098666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3154896633612303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.748277005248076, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5138009618473136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 5786
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1378248328193903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.804333557441589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.818670513917778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358844214560876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4163823243859706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0520702350141513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0717984385663577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0085633669389145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5694900286547779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.180120070984906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7418125713082284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5787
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12975638082378893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6828066998284654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155005178909825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6421105705443404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0726120706003313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7610003870261612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.097369909879929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3495063255738675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4221532399201249, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1910540230745632, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6016690576099961, enabled: true}
  - id: 5788
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13574182872561696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.653689664229076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05630201217188824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6851656384608453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28185809062863254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4893047756048925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0531866304517525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4422087748995945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5789
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35205389119788966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0491038993663224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8783266801270647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07795736187263791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1248936230789785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6042277569541168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17667740717930908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.870881873719195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04394646892256511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6379143731415664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7187442456991463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36567378005350193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13237935335157602, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9682899033349288, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17780990170882416, enabled: true}
  - id: 5790
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0519496516020215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31111645702705626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2553053110105155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2882355197256822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0102476535558726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40868077956149107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5995920246673225, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9412286183882892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0178612712445103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.160502976305855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5689712421391764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32477948150653724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5490558075380361, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6183379339201305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8540846380058953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2975468127585802, enabled: true}
  - id: 5791
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34510203302323994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.046582604052221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48490076317324377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7938756563034084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5532852550623086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434999948047997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7634256030610966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9472318336023566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5225210350927302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7752389139266869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7755645375448728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5792
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10188430554759487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.446260064743533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.224972479487416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7227213511251447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40382510440979097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6193241279041459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4981861023368306, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3796200933669438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7606683251449144, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34820972478375506, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.140130827348211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23531653058328866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1189293586897002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3168976898995735, enabled: true}
  - id: 5793
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5601345220436754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49485107988605803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6443078628249197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266999948677925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1397895753226723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44297807804530764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16358254269986128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7110829030427398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6160865419003259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5506198557820591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7922799263364025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5794
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45421382149601053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2689015993248114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18510746152161606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7881378248060074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1506100440415346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8596639386321534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6655660038233238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2846657115078739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5744365339357717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5795
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9051577021820352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.584246612108078, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1137155713714877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32779376319786235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2515507812831532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5741492168325635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6635838852408235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12654355274045445, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9783170288153877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3390847740841743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7678958863966239, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4480721742270641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1615780006410172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5792063142773272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42309613869722074, enabled: true}
  - id: 5796
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7764983740723534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5118268115861206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40481111357027205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8216108953629779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4183735396730142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9148619423343146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1057957662563607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0723067867051732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5635717238710501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0097515993902157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7508517903258154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6691946828595038, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5797
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24764395157524915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1563865925384296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3757943017245948, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1913279642327321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5597297288944167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08529526807860885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5396232110544388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8019366556621929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47597827516141117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8142156748123133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0697510783150705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4403598423474335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23428642010002798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6570690221840637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.581114698355162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6979704181032717, enabled: true}
  - id: 5798
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.954653675319436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.458591504541428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.261375906381038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7542339342140669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2709637085403043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0912359126608466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8509910920111532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48293631083073235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.981113675548482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4079390379522727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0678081843632943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.336171635357619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.110907248894159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.1600471891789788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
  - id: 5799
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3681547766513842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.311506447107446, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9998232896042887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4809005583169267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.358844214560876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0855333883568352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4351369876108897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5773283760573378, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.027029398213057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38914157737307287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9617371504467005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07681802288719042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1989473085822726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.030523427287271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.0572476714197534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
species:
  - id: 0
    best_fitness: 3.1838956731370116
    last_improved: 18
    created: 0
    members: [5700, 5701, 5702, 5703, 5704, 5705, 5706, 5707, 5708, 5709, 5710, 5711, 5712, 5713, 5714, 5715, 5716, 5717, 5718, 5720, 5721, 5722, 5723, 5724, 5725, 5726, 5727, 5728, 5730, 5731, 5732, 5733, 5734, 5735, 5736, 5737, 5738, 5739, 5740, 5742, 5743, 5744, 5747, 5748, 5749, 5750, 5751, 5752, 5753, 5754, 5755, 5756, 5758, 5759, 5760, 5761, 5762, 5763, 5764, 5765, 5767, 5768, 5769, 5770, 5771, 5772, 5773, 5774, 5775, 5776, 5777, 5778, 5779, 5780, 5781, 5782, 5783, 5784, 5785, 5786, 5787, 5788, 5789, 5790, 5791, 5792, 5793, 5794, 5795, 5796, 5797, 5798, 5799]
    representative:
      id: 5678
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.352874923018239, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14539535440110152, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1104738315824495, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3371535283998925, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08529526807860885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9409917331645146, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.38431904489477264, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.73778558262152, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8304927354411872, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7230200398606101, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5121006932845985, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8022564866725306, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.18357327635041, enabled: true}
  - id: 96
    best_fitness: 0
    last_improved: 57
    created: 57
    members: [5719, 5741, 5745, 5757, 5766]
    representative:
      id: 5719
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.10188430554759487, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.63808762808376, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5263510513483493, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6191886060977165, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5059813119010773, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.662916709826567, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4490158457510104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4981861023368306, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1466869115811787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.923370016709899, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.4659257766294633, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6962467969551919, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8881533623797657, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9595521890316835, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9963129254240352, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.21329449618801932, enabled: true}
  - id: 97
    best_fitness: 0
    last_improved: 57
    created: 57
    members: [5729, 5746]
    representative:
      id: 5729
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1044608483015909, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9385726509319072, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6169484424116751, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.92124795989845, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.043011998680755614, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.010900551102273837, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0069460334191533, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.883257954535956, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3555854586544809, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1506100440415346, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11098057874778822, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.185326106007905, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6655660038233238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6306980803188456, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1043952118314981, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7649304403739734, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.011339526213675, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0270323686207439, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
champion:
  fitness: 3.1838956731370116
  generation: 18
  genome:
    id: 1843
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
history:
  - [0, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 77, 4, 6, 20, 0]
  - [1, 1.7875020770774237e-47, 2.162424281837297e-49, 1.8135516390308005e-48, 0, 100, 5, 6, 20, 0]
  - [2, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 200, 3, 6, 20, 0]
  - [3, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940246e-48, 0, 300, 7, 6, 20, 0]
  - [4, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 444, 8, 6, 20, 0]
  - [5, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 539, 12, 6, 20, 0]
  - [6, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 652, 12, 6, 20, 0]
  - [7, 1.7875020770774237e-47, 1.7875020770900042e-49, 1.7785421104939052e-48, 0, 718, 11, 6, 20, 0]
  - [8, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 810, 7, 6, 20, 0]
  - [9, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.778542110494025e-48, 0, 915, 9, 6, 20, 0]
  - [10, 2.437182754478041e-28, 2.4371827545801446e-30, 2.4249662226375316e-29, 0, 1074, 9, 6, 20, 0]
  - [11, 1.8772107666275497e-27, 2.120929042075354e-29, 1.8810463737277926e-28, 0, 1114, 9, 6, 20, 0]
  - [12, 1.8772107666275497e-27, 1.8772107666275497e-29, 1.867801129595698e-28, 0, 1211, 10, 6, 20, 0]
  - [13, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956935e-28, 0, 1330, 9, 6, 20, 0]
  - [14, 1.8772107666275497e-27, 1.877210766627833e-29, 1.8678011295956928e-28, 0, 1412, 9, 6, 20, 0]
  - [15, 1.8772107666275497e-27, 1.877215523925612e-29, 1.8678010817890464e-28, 0, 1511, 10, 6, 20, 0]
  - [16, 1.8304774118723695e-18, 1.8304774137495803e-20, 1.8213020287015762e-19, 0, 1625, 12, 6, 20, 0]
  - [17, 5.0599729327236984e-09, 5.0599729345541754e-11, 5.03460950014121e-10, 0, 1704, 10, 6, 20, 0]
  - [18, 3.1838956731370116, 0.03354604460290059, 0.3170772687351504, 0, 1843, 5, 6, 20.01, 0.01]
  - [19, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 1900, 1, 6, 20, 0]
  - [20, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2000, 4, 6, 20, 0]
  - [21, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2100, 1, 6, 20, 0]
  - [22, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 2200, 6, 6, 20.01, 0.01]
  - [23, 3.1838956731370116, 0.031859338112446366, 0.3167916347925049, 0, 2300, 5, 6, 20, 0]
  - [24, 3.1838956731370116, 0.04846199208327218, 0.35588745739149685, 0, 2400, 3, 6, 20.01, 0.01]
  - [25, 3.1838956731370116, 0.03203831042299488, 0.31677975753309734, 0, 2500, 4, 6, 20, 0]
  - [26, 3.1838956731370116, 0.0318389567317363, 0.31679361958290864, 0, 2600, 3, 6, 20, 0]
  - [27, 3.1838956731370116, 0.03183895674560388, 0.3167936195815146, 0, 2700, 6, 6, 20, 0]
  - [28, 3.1838956731370116, 0.03183895678795771, 0.3167936195772571, 0, 2800, 5, 6, 20, 0]
  - [29, 3.1838956731370116, 0.03183895674279338, 0.3167936195817963, 0, 2900, 4, 6, 20, 0]
  - [30, 3.1838956731370116, 0.031838978038635043, 0.3167936174415561, 0, 3000, 5, 6, 20, 0]
  - [31, 3.1838956731370116, 0.03183918842313013, 0.3167935963054331, 0, 3100, 8, 6, 20, 0]
  - [32, 3.1838956731370116, 0.0318389567313711, 0.31679361958294555, 0, 3200, 10, 6, 20, 0]
  - [33, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3300, 4, 6, 20, 0]
  - [34, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3400, 4, 6, 20, 0]
  - [35, 3.1838956731370116, 0.03183895673137327, 0.3167936195829451, 0, 3500, 7, 6, 20, 0]
  - [36, 3.1838956731370116, 0.03213711324534421, 0.31677754380186685, 0, 3600, 9, 6, 20, 0]
  - [37, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3700, 4, 6, 20, 0]
  - [38, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3800, 8, 6, 20, 0]
  - [39, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 3900, 6, 6, 20, 0]
  - [40, 3.1838956731370116, 0.03183897333751006, 0.3167936179140079, 0, 4000, 3, 6, 20, 0]
  - [41, 3.1838956731370116, 0.03183895673186749, 0.31679361958289626, 0, 4100, 6, 6, 20, 0]
  - [42, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4200, 4, 6, 20, 0]
  - [43, 3.1838956731370116, 0.03183911118032175, 0.3167936040639669, 0, 4300, 7, 6, 20, 0]
  - [44, 3.1838956731370116, 0.03183895673137017, 0.3167936195829458, 0, 4400, 5, 6, 20, 0]
  - [45, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4500, 6, 6, 20, 0]
  - [46, 3.1838956731370116, 0.031895344723625325, 0.3167884152103303, 0, 4600, 3, 6, 20.01, 0.01]
  - [47, 3.1838956731370116, 0.031838956731835164, 0.31679361958289715, 0, 4700, 7, 6, 20, 0]
  - [48, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4800, 5, 6, 20, 0]
  - [49, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 4900, 6, 6, 20, 0]
  - [50, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5000, 6, 6, 20, 0]
  - [51, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5100, 6, 6, 20, 0]
  - [52, 3.1838956731370116, 0.03183938644961623, 0.3167935764234861, 0, 5200, 3, 6, 20, 0]
  - [53, 3.1838956731370116, 0.03183895673137012, 0.3167936195829458, 0, 5300, 1, 6, 20, 0]
  - [54, 3.1838956731370116, 0.03183895673137307, 0.3167936195829451, 0, 5400, 1, 6, 20, 0]
  - [55, 3.1838956731370116, 0.031838956731370154, 0.3167936195829458, 0, 5500, 2, 6, 20, 0]
  - [56, 3.1838956731370116, 0.03898102310931661, 0.32396352124951994, 0, 5600, 2, 6, 20, 0]
# checksum fnv1a64 4c8426242654998b
