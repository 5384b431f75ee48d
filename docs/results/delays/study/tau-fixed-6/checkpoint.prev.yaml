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

rng: 8970986033308278776 1659319634525661461 980929671103980035 2347269749486372896 10747039553696291757 2554752780421376869 8562977707834527105 4270317814894137271 4153283086460406526 16679656277363386101 11754429503151717821 14595273521771492594 13492789128046994390 12818653146242838132 16037701216365533764 2144748076682650926 7294378408196040636 13005834956799892607 16480661774611679948 13992536413397471418 13716075394415065146 13500800464857611247 10390495315080932143 8167134193655032430 6340673250576323589 10822237227265132297 2606403919672731817 17234942781034328243 762258593065571113 3263704955484519806 6661583697823632158 3660864671690734450 912007094485844159 5541624383761082630 11472201038031844597 10703368353338365807 13285621255530846352 16551537602254853661 303974070703163965 14514307525373614483 6513538620174186873 3381403520669625560 13704116348404083095 5173476758155092999 7949610836766452871 4529985235304581284 7907878685382599056 4197655964312774950 17029519641509759844 15752472384399618403 12861598095786685757 3267871904946757225 11985879230390102870 4260292618704518911 9373976479177143748 5796919639239292479 3495165925081878367 7101207179833110896 6620129120459741004 9092187796278488158 12951526300251313549 8871804856732693455 11029656387886679022 11601421862643919034 5434984482913947602 9717661123108599375 12000181629297940747 17945083318370390242 9931309666597475677 722313745991419970 9299734888945863883 18246887243470719406 1755073325742258059 12086987493863412500 496665075138069951 14351300808781784923 16349890298227953633 15401912119107627597 16736405613871306255 9670984761103045761 8351907546556201270 5425870037824459894 12283231559011708245 1930653303132617910 12522866739534672839 16838865764185975632 3855242501747454944 585836674137707798 327069038096974042 9851874062839516438 15059849403127783385 15425285660499122007 11493945945543461405 17883492340933813235 13339483401774842969 18362837952036881822 7554683012488697653 10457689261335969477 5669471313415605958 12931806694179071776 9226258335955958251 17318342465497907273 2872642419817407847 5108172236821711765 14225402990462051414 574305438576907124 12331642308571397759 596639845695919972 12368480698973482939 5826518563054489949 4768940195001701438 18296982762923964146 2505674705465972914 14063931443840893892 10058611006210576383 4456913804014809288 4987792411581083167 11275163383597412923 9662323252661985186 7540217072113065420 7384375762793537417 12990994692085455232 7336519563794800271 16880585017317312983 14215267813627966694 15104231288723970379 12020138471321321387 3630100979175939672 13929051703245301127 5874546944530311480 2414733877789638049 7532094781005108752 4628060122440145549 7425843339950000940 9591201118817631887 6439111283929846126 5677399451597756693 4702427446786248913 4604786321487737235 15299414630828479154 4690083330792350880 9216162891152411082 5039779056289679059 11058679574770265277 4290677165298442226 8223684356012910518 13044234890796298146 5871797169028643618 6774453636882337970 296426880829117764 10090399929624275676 15155951295004209022 4185026785106775170 7574615686308356637 4059672379025356463 3951987811418876537 7414979125519781342 6051843941160561075 7435356292165786235 2958980466962104523 4724057772365218533 12661408611403537331 941523641333894813 4591042437918170299 9015955819198197913 17292066762847676909 3576545291478544986 18422007610939966012 3042352330576913334 18053128991905586506 12417120098674305308 372022509497236141 5084436917878915024 986966931069978730 11742603643429458944 3648456029963516789 3792942629292742553 526007500037397989 5549959173595862844 2698589198892984647 16376658006908710455 5297411523348058561 4969589476240821391 6837850850484486679 11006349366632195902 4757631802399844678 14229780406359523400 13401270974876335419 10585028631893159217 5402710196574363281 11720018158432543301 11143759441384302103 8530446764312738665 3126043290525049384 8058106861144129552 2667366987719142423 12391622321692111288 15556631647941167620 13685540321430404633 17181386172423458235 17163630465184109786 8398897453211451047 15378997804638762287 13377619328026570224 18346564926699741007 9115615133526069741 18105720317088410053 15882054467395897966 233594586520557767 12690989297838819092 17807832866575911478 15587830118993106438 15611849680567672375 16124372885583586583 8909225037798288806 3511351787234235671 7344286194075186009 2841329372870476865 5572628405369191009 6106680004330558482 2186863159678840587 15509868557960009913 1499019409934924651 12714575259687437192 12371385221513963512 76254571042555489 16485248883812305122 4671163725558697196 9924950994760711385 8206890189929622638 6170539247641581259 6708601553854742346 16083072261066475939 16843072336823074010 17243224418166222663 14621061908459174436 12593283512175810650 998313893851794107 12571424322060787107 15536935702281117823 14017061877847357878 15571936155347186598 14888658477455215444 2105166996342749970 15878839153878155428 4465813597141818084 8941687655351282769 15140709799691532939 10556924380368688394 2418574820446914019 5716358938512979246 12297844833463651634 14781306206814393933 1143829194611169092 6008651856171466369 14851727059495682714 7483016344314491895 11532652846727601559 7565158608473360714 8558923654872438806 6089913993600008838 2057453464327077895 4463368847185160394 17074081265351717651 14445920178431935327 8633908525841952109 13521169816887206872 5504081914072713288 1811445781971434286 14098251492443714678 17494917922580702221 17227394253510672969 5349005309903668976 4649099957912410713 14505436682000082964 8489049793019941424 1846754386689195980 4757505651017820652 7747755543931260822 265538961403658765 87244330942716371 5301874696792649734 2493955007091622074 9168017193936672584 917391195054367690 44870190499163545 12125878303591143399 6107926721116258478 1601874502144914614 13691242037586236260 13888454748417946138 13972676694584902240 5502528496755903886 9042996074329297014 15038325359399927272 11757317864758430839 12350696734613913711 5732098585354690025 5543119596086892299 7596870079961116114 12991967303417878840 17563034305601387716 9057516680362985149 9775815333547069908 4751096959884350851 5178382370141372960 5673753395598610592 6811416509222865265 15955085440437101953 16476242809539160501 2818057167690882693 7567581478123595141 120
next_genome_id: 10000
next_species_id: 154
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 6, 21], [10, 5, 23], [11, 8, 25], [12, 6, 27], [13, 7, 29]]
  splits: [[0, 6, 9], [0, 7, 13], [1, 6, 12], [3, 8, 11], [4, 5, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29415206303637387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7705601885791645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154320734366935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6392557599418287, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.807526067870063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.040902386507417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15186016035625233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6524302187819692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729926602658693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24892557081247957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4429004834680701, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.108905680582052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5732055238263065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5661375230303594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4696094425413535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7732266190402872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.521198277993777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21069833216993297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1941579711836623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8874629425052915, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0559912726198024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0547436845188973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.435884476035752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1280885009528814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8213868623171154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10272426202403179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.555077428661275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4519421542469133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.005559702147133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2187182470414546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5699295551573959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8985617184920693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6291868414460047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5657033457085927, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8549772877719224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16402727739472922, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.161435921673152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44331803778484313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2844492537592072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26312297293344866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47116661711141306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.988627231949395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1926049476049263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7084074020236437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.005559702147133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.289240374909946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32611793855779536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1922501370763205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.296115089859806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9701744324385859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.610006010381777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1282199452609145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3866905077294705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6380455629529056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5704896426186361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.05651265143767359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796844630907434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5906718023421846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49097757896095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3878669969686563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7934295007384038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3416540252307253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0440677006453853, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14246509748934533, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2930355429725229, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2187182470414546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0926141355003055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.340585738886045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2909706270988457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6291868414460047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5922202217120798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0246032074913023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30840358848020655, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.578723774496309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.610056428131579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6771697724143078, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.019519000128203, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8650967365536761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29415206303637387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4366184880576567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2139180498353935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9945064280805773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2450809857767595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3935463969367241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7705601885791645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3109896986849847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0389433613479615, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154320734366935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8618404850145402, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0559912726198024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5699295551573959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5255883820079168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06385547551073578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13136856568167832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0079637605700218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.555077428661275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3274030426676183, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.019519000128203, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3509003934622361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.189931393100842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.551706193416055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.307889183124173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3033413389097336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3233055126119522, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6689617869559383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8932746923525927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1145499191278323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014992702242008438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6577857002109151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9301326106661627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8627595474364025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.322711694897877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1500705274706004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0645665297722906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1562891208180195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6392557599418287, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2978809708822445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8479827616450792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.256684138819354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4911108567893736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24892557081247957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3729390319505572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7705601885791645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.292638664583394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7259068891602112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3154320734366935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.243534654229676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0370842557163256, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2187182470414546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.466109768875636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5255883820079168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.546053616936317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.165120104976375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6919806153295665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.578723774496309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.610056428131579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9772053679371356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8538653037442485, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5314644413488332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.775752061519816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6444858943526908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.319330585104111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.555077428661275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.109921972487327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9208851006163951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.005559702147133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2774396861307427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32611793855779536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.112248042907799, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2675342542157164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8402833330031594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8841256672849007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3871860853475346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1474751053080805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7903504208233174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9865942106248534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5123957811090714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6214661616779762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.039643385598111536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0431399819183922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1542762821111905, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.077006797284917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3699766468660519, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.859273480080873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15562457776127986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0315786868448096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2870710738816333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6921966867389648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8688954338731719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.007156814382959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15186016035625233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.039300317005399085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5989135733368776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2686950672756452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2360206940524483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.02725059542774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2990270630232241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5628619023627447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6485394048487274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.610056428131579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8936415981378973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5084627642718267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12046920047011966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.019519000128203, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7592807089921638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.775752061519816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8068210099614224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0148980094216595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.005559702147133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5859641077322388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.002715270183713925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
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
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9410968294220345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1443145500699215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.775752061519816, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15186016035625233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15060247904767088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3878669969686563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4124094933866345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2360206940524483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.02725059542774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3363797880041774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6342228863621524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8348888586326023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6485394048487274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1579846687724011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4937009431143302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5084627642718267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07568361377707519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.58749050480864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5361036742309508, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.005092544763939388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.327763081392107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09146123046912424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.987642850998039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4911108567893736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.331253274694504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9926051821334037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2538843248080587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.108905680582052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5383193326562425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6023868344454467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2832313998870215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2014368275009339, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.022538601801631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5699295551573959, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.466257870653786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038208807183336635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5426992687009293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.610056428131579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9696816789913212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3578472325777664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5853439403465766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.979632345553604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.247539781590957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6396175967916164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0048580796432227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41767241402124355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3603940603716504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1168970189626706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2253885309864594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8534543828194656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.834849153568596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47847424973033104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2878366189675702, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.979632345553604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1103446723006813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5213767000493404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0703779301507144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2253885309864594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.351056119726959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9811120537769312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.016505628752405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5853439403465766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7663226697537695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5276898765194828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6493764264896168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06036653948364079, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2415693578392557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3619028809892879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48060504725800146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2803732818018827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02550912665896693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7328839637951775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8981138297024747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.3851406027518482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8130904607635432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1466428354326168, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7812134041148484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2340860542179115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9912463745783624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3603940603716504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.305597196972046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.017484901516006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1805625116315508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5772689261361985, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7104123733578253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9769877910732505, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7985667784815798, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8382708017790272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26678335231472494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9223772191094226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3736788041293345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6337901727346487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9726168520152927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.037955966266770225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9536176957796602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.560369639634418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15819798981642677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43174456940875405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3603940603716504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4615870564261524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.674149093625215, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2253885309864594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4006367896009517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7008615756267114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47847424973033104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5985838369236576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8725673058887127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8331788710271856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4847209743587551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.442980101009959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2116596486096727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7024111735406473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9002125368104466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5520055563975677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2898711311772337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3788437329092905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8627333020813721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.012507638382027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5131064778816268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8516892724661409, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.431992242413197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26320357533076566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47847424973033104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.328001463851476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3473773627840402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.748920023330897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2969034931719032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8535778027127895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.35654023384838673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2253885309864594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.834849153568596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47847424973033104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1915311823396204, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7099444364546468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.906680008414389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.155848495213702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21770913935499048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.200308319509946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1771960834997222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7138050999115657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5853439403465766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9210549871026308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7916708333429243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36864402949986813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4166829504550831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5911333181611474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2587699856030596, enabled: true}
  - id: 9935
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3490956599753126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6848921894027065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.811371635688418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26527675664758377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4577564262058647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0746743938633398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6830495804711283, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3368813519575914, enabled: true}
  - id: 9937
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8382876046029004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7471412726208895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.163984347137746, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9501821793801928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435859528135341, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7527393977330458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5626837011220158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4532673340168807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29612085108780417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2521242718916445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46333010584934836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7050541532415477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.463125755856863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10543513140227512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9615201747657953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4977298341056314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9940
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.927031577068403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5332739630131884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6666547415017141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19152878732899947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5898260028254168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13742512113593353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5156448492621806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.098926801705898, enabled: true}
  - id: 9941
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9559251581135831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4078798775285062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4111779350559964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4110546224527844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9306519659603714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4577564262058647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2619491175527998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9942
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5014324006627218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21518055834758543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6807820944806384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7409044867313432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5263631565077516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4999948651662094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9980048306731697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9943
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
      - {innovation: 0, source: 0, target: 5, weight: 1.7598343640922873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37517040829172565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2100616319650559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7392205636552422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204958256187391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.027229405598971135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7816658096858595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7510788217637674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16360825237788332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.516361130930428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25414851373814296, enabled: true}
  - id: 9944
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0615748325396959, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9707206947598026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12431919940429165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3785751423600282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6287873504723605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2962976737624046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24398002726939877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.109752985221581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3490956599753126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5014324006627218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6060163535741878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0365580863426147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23469610339354552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9720090089320093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4577564262058647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0746743938633398, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5134438279424924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.949834909726402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6991720080012624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8819795966185753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062402684432094846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6945476453337838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5155497229271737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220635336400352, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2480150888992938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16165169458676898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5452377043386012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9036883707597922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9947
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1593751529364082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17922522279291708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8414919505593412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35035111539675834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28180586899508014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9948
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11523211222457391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39400110757656004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.176505319376515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.636357695074346, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5467140224576976, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3490956599753126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558354715858121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14214837853678497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5014324006627218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9654839969582434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1692969260938209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23469610339354552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4264344238447735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5263631565077516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6979364003862876, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6398379047827447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.608226868452209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32461168944316154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8396291265380051, enabled: true}
  - id: 9950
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339030353760867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1500932686556848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2897024386266471, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0812824442809794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7815788970375719, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9134844688913494, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3490956599753126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.396500378471352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21488853274261382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7669847187241359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8422580734892872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.064141844783016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23469610339354552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6489408534811125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3754220782889675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3000026136587282, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.854013261076301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2772380312563099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5784850248632734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1553466431819128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3207382221481625, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6658961655511378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.751611754483419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23026728036324073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9789105838747616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9954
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.708188273057761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7535485111847569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1983974190379159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0043350050953643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6310930240673782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.905172864600273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4697263238543155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.101009259703558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1973305397862044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753950700485064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6854871279970228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7301272575758988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5967269860511745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29179090441747524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.516351948003831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1983974190379159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5325798941132676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6310930240673782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.206893079521066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.101009259703558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1973305397862044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20788593353190365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7301272575758988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.321254083930463, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9956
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.708188273057761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9587221038970135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1983974190379159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5325798941132676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6191210841876148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7493916175011819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7126105797950835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.206893079521066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.101009259703558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1973305397862044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753950700485064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9255960901882077, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.144370268176724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5967269860511745, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.708188273057761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5306664409180383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7588746706870539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6310930240673782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0526210692150277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.262878865648036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1973305397862044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753950700485064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8256121424384404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5471385083966507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7908800732720593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.708188273057761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04540781841600822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9267222139739321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3719021408082326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6735776023065885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5325798941132676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6310930240673782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1513750433308567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.206893079521066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.070250214620872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.024683024481075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8753950700485064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8208165859161525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7301272575758988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8057801238517839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3518818733636747, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7803412286512736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05648341433857465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2624150678793713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.92314216547349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.907744379405735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5008534557397155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28562643758355144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8518949312305117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11456598263979889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5118600078097846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2735564296524569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4881969682399103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0770310749341416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6064674044374676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3542166376126522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.408245977193824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3804761456073018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8900498503831451, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4881969682399103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3808101090566889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2669499133540356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.834933359395812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5452378076609876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9409314034419303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.651122181624334, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7781539096540728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08768968543572658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7451940198209215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6935038250515795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7413105326071323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47005955266670507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28560362807807327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7403677742925574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11725668684804583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8659376423617986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.601785356269972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.080213338654206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.478133976794187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5352477803051214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.745419843799101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3892867186342306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9548751805336086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7961531555238648, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.4545829537544743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.053757610225275, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21146536622350343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.119582939881321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6064674044374676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3542166376126522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28306475563602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46561027848649983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5310235934510144, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5064128621604984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.251325671692293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.471773265569307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20331457414186124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.398212260579962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4619091326881475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6157714655482254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28306475563602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3401779532425673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8266204625839992, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7753784069725053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5665682863674082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07330565556100876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3335137112165367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7398925022469105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.631316331551794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5715475360485913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1045615169059375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5447016611216862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9969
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7148692228643998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06935842588812419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.858160831093925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3862443557901054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.709548039429857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3702040900569329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.911729655651527, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1036088896130687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9743139667534131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.43365407069335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.165888649612753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6317631687429515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7916881942402805, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23884627820157023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.563400825588529, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5935139297403709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0460467519182453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.398212260579962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4664610982180006, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.763807327915411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7310893238812609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9133176187970322, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0401820947797784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9018277578448741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3925953132994011, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0162534227108986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.265551726105343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1699369786994462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9903458290899183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7282989385014988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08408846946436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8900498503831451, enabled: true}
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2735564296524569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6617813264487181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0770310749341416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6081954919963752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3542166376126522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.408245977193824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5199622714296535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.007856978278964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2045880193442222, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8725178833139537, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.633290443335027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3808101090566889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.544760591938708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5005786430519814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0515282247232598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.857787645484506, enabled: true}
  - id: 9975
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3752009852146632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4235341017097816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.887273215743013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9221978044745587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.462337767948444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6933276381775819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0696404135751254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.022890035303890333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4065894070286884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4872002462948746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.035868334398010404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.392139936661342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8214759735960357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0226685880983006, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1933477638650982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.00452382992758904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.408245977193824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19753028688239616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.527420412965428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.761100502092856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4881969682399103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.13188415843987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0770310749341416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6064674044374676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5924148123019142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7050107217334447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.503705130181566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4109466576842475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.408245977193824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6023047206278938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.888767382702548, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3804761456073018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24870816288604247, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5078517519483159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3808101090566889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.442616178283438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4404833593343368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.739298092859614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16522554810239382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5410039589254154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1193052206236365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4881969682399103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.222695209988332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5598678860676811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6064674044374676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.855746199744725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9865258539592343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9408529158178307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25224583892867836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.408245977193824, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5218075371064026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5168251798649852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.002522550558471, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3804761456073018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296274357433685, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4409232276872866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.398212260579962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37356507346362045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.543913095148853, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9600867845793832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28306475563602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6032121129257474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9018277578448741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8436507366721597, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545712889737558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6970014973560401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6310561706569822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34518076076163573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9064594394549506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9527103513377928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06255684883234297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.77078400121341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28306475563602806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1683065889188975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.065488930675065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8426894461788055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8065570864579357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.007696200855741631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.442713511850075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249191361707469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9138609543848428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.693489640771754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8401146145201364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5763221290219682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3702957394236098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9652717447983054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.232307904096324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5443777687760911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6113775962239547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.343145898759681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3702957394236098, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.352329648100789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249191361707469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9138609543848428, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8511801026814196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8401146145201364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.01901537395912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16644540418855525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.8769418763518164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.02518609695722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0918883937722853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.414310466771961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4303619475677487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.330662235108707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.005429458827349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.478955233783887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9427723617570556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821077662321976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8286334720172521, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.072772972965638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10927838866620279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3647579339893734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.717180360877312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.663858525302823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8512288745938366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.430121605542203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.253753333033168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3217540700025978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11648026156241703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.472494677179215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.958916058363754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.061410331705284676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5288590977431625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1790781431806079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.542723997294795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.478955233783887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9427723617570556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.018015027490096147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821077662321976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.381317859744615, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2036841558927897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249191361707469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.693489640771754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8401146145201364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5763221290219682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07906188946470971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0389649133147264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5414276888361322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6588184546892526, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.085066175598583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7090842068503235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.640299311888774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8380436419019355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8865479220046764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5763221290219682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6960062475330082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5045172177077593, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.32573618117317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.363231997725029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09180497516180738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5575295960760578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9042551113190976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.161888916482894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35438810278705146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3867055738042855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11648026156241703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7147717745849733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.464028058343165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.113366174438214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0918883937722853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10927838866620279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5394470666102773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7033978360596145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9427723617570556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3217540700025978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9100315160241659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.453814153167081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9579887837696086, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.363231997725029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10316531208494586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.670178723015649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9827144704381312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.253753333033168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3217540700025978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11648026156241703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7147717745849733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.679439879496221, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.102284465553319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0918883937722853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2742063734576119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18402232988045408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.92111349421387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.444477837209762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.658621459205873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821077662321976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.32573618117317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9087243036319237, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10877347879486332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07683349470317406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.118476502229738, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3560011272088763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6162044976306722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7777985213632914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821077662321976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.117169297540672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.739262208522129, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.363231997725029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737495842912219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16142634109471832, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14739456782963636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.342441025868056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3404984432001301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.4716523755051463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.021160745668183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.414862897734191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9943308047863715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2924370041146962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.054852721846017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33078351003268924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9531679729580423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.723379647707957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03999214114526416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5892284110953891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.822443306579852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.253753333033168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3217540700025978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11648026156241703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7147717745849733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3281134687057732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.32573618117317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5435230180038229, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.177665910206973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2187182470414546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2672479442171913, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.027953181041219112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7383530718190403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6291868414460047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16269043500526764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6967559520283058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2990270630232241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6393586001357578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.336766520535816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.079823176121215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.786364656545722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3118047819517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5883688085784249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1794582701937086, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1197202359615597, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4888952807940333, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 12
    created: 0
    members: [9900, 9902, 9905, 9908, 9909, 9912, 9914, 9916, 9918, 9920, 9921]
    representative:
      id: 9876
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4449119926977403, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1951173114868785, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16101233903261586, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3699238047934146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9933132006137542, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.3458356651418413, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3545300100435211, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3249050180200652, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7140071195296387, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5653239329126063, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.378710129603601, enabled: true}
  - id: 117
    best_fitness: 8.750622197702729
    last_improved: 89
    created: 77
    members: [9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934]
    representative:
      id: 9819
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.979632345553604, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9824642763670877, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3334112718834747, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1350221222482898, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6615134130553635, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.46036018626599073, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3603940603716504, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1295222598450299, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.1327292609596236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2253885309864594, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2866604108417414, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.48232227056196686, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.834849153568596, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.47847424973033104, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6177986172505208, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1221935343483869, enabled: true}
  - id: 118
    best_fitness: 10
    last_improved: 86
    created: 79
    members: [9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951]
    representative:
      id: 9837
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.08574120468213342, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3074930599336358, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3796221087980707, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3413793526135686, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.19099203602039005, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3055599600532606, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4348127977316333, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7837712630841271, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.575844227077665, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.16267556200156, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3427281711413004, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2330019192355925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03994112012989953, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8999593671852935, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.108420102907115, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.047974361189200454, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03910848638500902, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.6998261686982796, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7699178704493699, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.224024096339853, enabled: true}
  - id: 133
    best_fitness: 8.183502628226844
    last_improved: 93
    created: 86
    members: [9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960]
    representative:
      id: 9838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.185639050893488, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9272615824564017, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.31345350792679905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0733820986984157, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30119069793579245, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4801101269425704, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1523650807561205, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.000782487292475, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8091020315279507, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8842037807465994, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.664203327448072, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.479264486522815, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.33130495521558845, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2016369755623908, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8541617014822538, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.051815723229971, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2760027504941098, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7778329556959271, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7109696706024191, enabled: true}
  - id: 137
    best_fitness: 9.83514906236102
    last_improved: 98
    created: 87
    members: [9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.050717145508931, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2699876085624422, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7452632922935769, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3811388935421718, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3808101090566889, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.16708847747624198, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5005245918926953, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3582687964882236, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.053980335584089, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.6874244699643413, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.33920603126377236, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9275096308710309, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.164053793988969, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3190667355336326, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6344684839797392, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2002383874039306, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9463072816587195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8690903593235305, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3527222755022765, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.677566646750543, enabled: true}
  - id: 144
    best_fitness: 8.000000000243393
    last_improved: 98
    created: 96
    members: [9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.0681129463543755, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0918883937722853, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.4652727313313414, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1603436444538565, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.13058613732078145, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5893959945429064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9680789464790309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2564479782174367, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9935310222757525, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8960534459235951, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0416085828362696, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.478955233783887, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.9427723617570556, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5835246137297434, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.885961239620277, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.27743101670921305, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4965159973720477, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2821077662321976, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.34664718490704, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8286334720172521, enabled: true}
  - id: 145
    best_fitness: 3.797524057018048
    last_improved: 96
    created: 96
    members: [9917]
    representative:
      id: 9809
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.177665910206973, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1086999679486753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.149685964838291, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.18810799737345318, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7383530718190403, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1223347273261772, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7856501292825979, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.11641271801075637, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8349699170606614, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13386313673338995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.9883581008820808, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.205942401173528, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0185955932885153, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3118047819517225, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8051403421111123, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1794582701937086, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2523460879245234, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.348286846751366, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5857903117689759, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9903, 9907, 9913, 9915]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.05561917301697061, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1086999679486753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.18810799737345318, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.006269335852212232, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6735241502137936, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.6291868414460047, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7856501292825979, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4827897800145782, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4122077411770777, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6393586001357578, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.336766520535816, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.205942401173528, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.329917732386301, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3118047819517225, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.32155167047377026, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5084627642718267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -5.611534658851954, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4888952807940333, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9901, 9906, 9910, 9911, 9919]
    representative:
      id: 9901
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.807526067870063, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13991230360353746, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.040902386507417, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.15186016035625233, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6524302187819692, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5636312661740455, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6729926602658693, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.24892557081247957, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6677863738810457, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9547983737968166, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4429004834680701, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.108905680582052, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.5732055238263065, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5661375230303594, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4696094425413535, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7732266190402872, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.521198277993777, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.21069833216993297, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1941579711836623, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8874629425052915, enabled: true}
  - id: 152
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9904]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5011090128885074, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4629257887616687, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.161435921673152, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.12642709759705478, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.44331803778484313, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2844492537592072, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.26312297293344866, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.47116661711141306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.988627231949395, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.46081899947583316, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1926049476049263, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.2664786830229926, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7084074020236437, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.005559702147133, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.289240374909946, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.32611793855779536, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.7951052568545816, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.791179103973586, enabled: true}
  - id: 153
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9922]
    representative:
      id: 9922
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6590273100566932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6572981072473726, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5083725718445584, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.26784246120177024, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.44304357355638346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.3462344339368157, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9576131251412598, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3768572096179326, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7336156227275037, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2663702719127508, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.752534641834867, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.092753354211042, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3082655359925464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.23558810942907837, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0147047419843997, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.29896375034038813, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.13078945588372798, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.16064563445720453, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.306773665939088, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.9141674519472267, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1188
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6883974293181728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8982076967608954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5662788678303416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5450675824445963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2238579050840493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7808299000116697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6404705475018413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.981862106646253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09034634248769173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12249548693290457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8241356285548884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7675347791137468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.664647317668392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8741201403244324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9600464600308978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19572952406499278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3540035986894021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.495382113235287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3435011837635142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.085022069747569, enabled: true}
history:
  - [0, 1.23464494001105, 0.015023088965188829, 0.12512089879641397, 0, 48, 3, 6, 20, 0]
  - [1, 3.4703352865209487, 0.06904492807294942, 0.3744083418702207, 0, 142, 5, 6, 20, 0]
  - [2, 3.4703352865209487, 0.06556317642472238, 0.39303202880920957, 0, 200, 2, 6, 20, 0]
  - [3, 3.4703352865209487, 0.10249901660483862, 0.4498611755886516, 0, 300, 4, 6, 20, 0]
  - [4, 8.576530230224156, 0.31969768349389693, 1.4109522230990645, 0, 453, 4, 6, 20, 0]
  - [5, 9.190394367225752, 0.3072696527859216, 1.332061339383055, 0, 564, 3, 6, 20, 0]
  - [6, 9.190394367225752, 0.2204050037041329, 1.0422665213937394, 0, 600, 4, 6, 20, 0]
  - [7, 9.190394367225752, 0.2232425764408513, 1.0702995571551104, 0, 700, 4, 6, 20, 0]
  - [8, 9.190394367225752, 0.3073932646886611, 1.108962047571005, 0, 800, 2, 6, 20, 0]
  - [9, 9.190394367225752, 0.37227277252100494, 1.2525279295820564, 0, 900, 5, 6, 20, 0]
  - [10, 9.190394367225752, 0.7550591526514251, 1.6214624681489598, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 1.033650278853139, 2.223492155274114, 0, 1188, 4, 6, 20, 0]
  - [12, 10, 1.046823779417706, 2.3404752028132707, 0, 1215, 3, 6, 20, 0]
  - [13, 10, 0.9294293583737128, 2.309416545716326, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 1.2788149835595697, 2.5482831029098376, 0, 1400, 4, 6, 20, 0]
  - [15, 10, 0.7026834044753707, 2.13148464424434, 0, 1500, 5, 6, 20, 0]
  - [16, 10, 0.7845909140133613, 2.3078235158694373, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.8176498718816076, 2.1388333080932322, 0, 1700, 6, 6, 20, 0]
  - [18, 10, 1.1413665353363347, 2.6925201319686916, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 0.7981001355771309, 2.3248951055037383, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 0.9015394182610195, 2.556735116711227, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 0.8975359704068664, 2.385101106122034, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.2254794251910877, 2.4872297136799295, 0, 2200, 4, 6, 20, 0]
  - [23, 10, 0.9833395358226963, 2.3440426558888596, 0, 2300, 4, 6, 20, 0]
  - [24, 10, 1.073973514595905, 2.2704127967020553, 0, 2400, 4, 6, 20, 0]
  - [25, 10, 1.0312878319095005, 2.359137397276168, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.1195136125009497, 2.7144146091967754, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 1.265525476263445, 2.9168507810832143, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 0.9820277260171069, 2.6490483272378507, 0, 2815, 8, 6, 20.01, 0.01]
  - [29, 10, 1.5196601994393557, 2.9348015608793654, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.1936957328978661, 2.7931301287190915, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 0.8637211088716019, 2.47472223365072, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.8976419619175418, 2.423174170266557, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.6501265384488483, 2.0774078036656376, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 0.6912711989040724, 2.2827715315508303, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 0.8551356937498152, 2.492747565396336, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.0391297890195876, 2.650878210207803, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.9471907576535707, 2.5895707787240565, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.3983233535404351, 2.9475398192869773, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 0.6834985420839236, 1.9603290472581874, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 0.645442346640905, 2.110848631555133, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 0.967978073546569, 2.52236142330014, 0, 4100, 6, 6, 20, 0]
  - [42, 10, 0.9372941368014253, 2.4236620826861133, 0, 4200, 5, 6, 20, 0]
  - [43, 10, 0.784977644046923, 2.281335148755271, 0, 4300, 3, 6, 20, 0]
  - [44, 10, 0.7412735874671934, 2.043579964440635, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 1.0039164105431895, 2.2908444297054036, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 0.8200247202397278, 2.148144248330466, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 0.7836895323451906, 2.1229483012054056, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.0474649018178013, 2.313567990198543, 0, 4800, 3, 6, 20, 0]
  - [49, 10, 1.057755953978891, 2.320058436313775, 0, 4900, 3, 6, 20, 0]
  - [50, 10, 1.2939427027935397, 2.6335403082979063, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 0.5861833810493198, 1.9530980674346345, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 0.7369543807186696, 2.058929083689343, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 0.5276029454571171, 1.759787698750894, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 0.9570166099343647, 2.2253864655615856, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 0.9202866666847563, 2.15202830249587, 0, 5500, 5, 6, 20, 0]
  - [56, 10, 1.7007460618136343, 2.78507332508071, 0, 5600, 3, 6, 20, 0]
  - [57, 10, 0.5993958645928086, 1.9961764715527341, 0, 5700, 5, 6, 20, 0]
  - [58, 10, 1.1979259135410356, 2.543877786496613, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 0.8590334811168535, 2.1108265540903006, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.8152115757236515, 2.2567982521390513, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 0.8510736056166813, 2.284186048411557, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 0.8916034186383368, 2.0848409153475975, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 0.5258337284920982, 1.551274839824972, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 0.447137295949283, 1.6049760253752992, 0, 6400, 3, 6, 20, 0]
  - [65, 10, 0.48010940415609604, 1.5523703624363563, 0, 6500, 5, 6, 20.01, 0.01]
  - [66, 10, 0.8697709805191545, 1.9316711448773933, 0, 6600, 2, 6, 20, 0]
  - [67, 10, 0.9604088092149397, 2.0858309448207764, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.0097040961731814, 2.304621753601762, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 0.8159413856982843, 2.199117796898515, 0, 6900, 3, 6, 20, 0]
  - [70, 10, 0.7041286432211642, 1.8954204746802934, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 0.7155996724411336, 2.252596254866926, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 0.5346238196179481, 1.8592399832049074, 0, 7200, 3, 6, 20, 0]
  - [73, 10, 0.7610611232093926, 2.4153348845002927, 0, 7300, 4, 6, 20, 0]
  - [74, 10, 1.3387251352991407, 2.7864796457005276, 0, 7413, 6, 6, 20, 0]
  - [75, 10, 0.8727857234320324, 2.3268850396749654, 0, 7500, 4, 6, 20, 0]
  - [76, 10, 0.7575995128503145, 1.6887685215562944, 0, 7600, 3, 6, 20, 0]
  - [77, 10, 0.5759488357027898, 1.4173557201841267, 0, 7700, 4, 6, 20, 0]
  - [78, 10, 0.5545123559920541, 1.4843143452356733, 0, 7800, 3, 6, 20, 0]
  - [79, 10, 0.8615686993934574, 2.103547625532489, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.8688853327018407, 2.158344783402172, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 0.8898681633438632, 2.0591351412726184, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 0.845416798536607, 2.0792343507057023, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 0.9583056766971745, 2.150621663429892, 0, 8300, 6, 6, 20, 0]
  - [84, 10, 1.0124646257137855, 2.339980711541948, 0, 8400, 5, 6, 20, 0]
  - [85, 10, 1.0209276293909715, 2.4127321434707496, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 1.1213109614155357, 2.6301348541849703, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.1674735437994113, 2.6613465629509516, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 1.1115914005952547, 2.3826533193472863, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 1.3220251738226938, 2.551648669231821, 0, 8900, 8, 6, 20.01, 0.01]
  - [90, 10, 0.9842872651214399, 2.1941936058447506, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 1.2390325518877967, 2.1931724471048644, 0, 9100, 5, 6, 20.01, 0.01]
  - [92, 8.750622197702729, 1.1225066737673182, 2.0385264054980037, 0, 9234, 5, 6, 20, 0]
  - [93, 8.750622197702729, 1.255608995006197, 2.4734294789586624, 0, 9300, 6, 6, 20.01, 0.01]
  - [94, 10, 1.2865969161638433, 2.502788044676192, 0, 9409, 6, 6, 20, 0]
  - [95, 10, 1.351930011922914, 2.6063601567410375, 0, 9500, 5, 6, 20, 0]
  - [96, 10, 1.306086516735848, 2.5307884478556466, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.2215305880713454, 2.419510676703546, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 2.1476888721594225, 3.0525104631380957, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 a5ea743208e50e62
