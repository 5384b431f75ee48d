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

rng: 4098663056435323630 4300032627200417015 18181436114556392958 15678960784810418178 7824584520497324886 17404398726857007101 4935124204811136302 9955177104510733510 12356549559183482644 2027593210435168816 8628307997769128547 15513000765905702910 15037391900135755775 14382012278716550264 17643700454108994100 2744495087335797859 13501533717819185919 13816534687936191328 811567909867919068 358609613776822278 7734890188894175460 15110920391656259512 9663410450656730596 12344502362341102804 13608956205599739685 4015860684710809788 1447688610937632170 11677398537583650413 14118757159725072944 12980007135415136811 9919622480003032001 7851009530173880229 9164862088793330172 13114067412068323366 5884548902094147513 6678610092777707273 6162981602788982430 10539653510319460646 10542145784327220969 5982354396269371907 5140461519406188456 13271137774691276671 5974200264392094571 17972456065352299035 7920462154976740341 14670670025070423890 5885402311340665672 8743458363394540257 5369400652896194766 2602040471831155788 7149860099337565364 17688205004963916672 8154281909180341777 1095029133823150965 6514670073519351753 2566585349187664826 8550970455135126790 13541099027964983079 17794523616865740585 3941390121222055334 11734683303371128912 11990174084477518266 10585843620347311818 7807633949241022667 6007947562556437159 4826579766677188217 2272077041547910037 1412279002204791324 713689376407720755 3105016923944281716 16020347185945290561 11137854750870178346 3602825734222508288 8091108697283327732 15165978954151444976 2918402409624696681 10778252903846403461 7906907014311147633 13035310960153470365 8614739148702918925 11859101168786060898 4777569968115940321 18013197219337262580 14765462254613614730 12851836014048219050 2288167699453351130 13916540500325807924 8681383058862234313 755844859235570572 6273419183634542420 50011197407474414 17653818887736332696 8383830571819311987 13745342987747915146 863249362476336375 16577984115800017036 2381087840297074295 790525678408583707 12204593736433691121 11636496718970933832 15030743691864986042 13922301689821863569 10165239679267250937 5926491967617955089 10479640161292286327 13713196457794503463 12910001280085789987 104044283492237492 11718220501355378996 18146133404852609625 1694282527431639380 11921786893749827192 11853769752887849246 1345405683082522557 15420973454226851993 1504226523481409766 6528887469636580435 4500247517236732323 12371451718417963094 17977175228082320800 12300066970442357570 5337912003224781474 10589390023197200618 10433118588641175551 13762057241584509328 11239136350343641631 8465895120876290239 18136766164318795314 7844839268889782143 4308281959974362532 11214855614698352562 10623488018557927241 16775614264713759592 3039606062515766257 12128646041180516180 9726549470697692541 5568216415976884073 11716742202422253579 13971945753982571515 7288977951258485379 15625076595741116055 430678968707878138 11235489409236785240 5992502039270444529 15296133800481138743 10077044309845849803 16680060446573936604 7798494883838591182 10156645133937619047 2013332925457343988 3915729326626161379 10548666396386471394 3589803684587504634 16291569916711153925 10061746301421424322 15646691216934671429 17575937439782368338 42536564520131325 14978719761361778529 4341926011909830721 8349691716833477386 3488240327107716565 6705440419080334785 7244503908287686024 2738027186670468506 12383842977787613899 6276742501612094107 11853760747440972934 5462674503723005247 11313996404286757809 11622022093099132501 863221187833991026 5118826237416691900 2128254289856786330 10490087364249137734 2994096729446191020 7793707593585209810 14130562108093309188 7474927794373744475 16555392534507482138 1320090223820398148 2264284786437308271 18064440089471099548 11620927372916254275 14791863657366061697 10068995343603689625 1455802932544474356 8298738055576504394 18236006768071824029 6838471977101472340 14339517054515911985 9275714922062332829 13485943921256596068 1566523491158153389 11772746844318599332 3424578972467430322 12601509178095506860 12612809431781634904 12168921472963680812 4798427490662820984 10364546748934660534 1560035831378784859 7228286204968517730 684468420503983333 8531856231284919460 16325292897029220149 3661671627446013867 12956755433395554962 14858237583794267302 4572210063034842463 13742654189601561354 14886831057671458862 1469185599995658838 10400996453295779964 12689303755604026884 11778147612822317320 11032693032647351184 5730052069497135267 9808750655575783415 16182801481398706826 10070065063363236510 10712851613824417285 1109454606600608498 3937215514824276508 4125615747712516419 2197686315502379266 4375147003496578452 11216289671895264967 17431856240768145480 1536117135404446942 13118112062101633027 8024801744029593209 693294938920625188 4718214066501719446 722781786910435384 4975565890887076757 12811579965360900960 1850727154016946810 13061719867203379086 14764691779643758701 161360069633174985 18239280032429193300 8854670916994911188 5209995960555185414 11150986831113564101 6728415996981525009 7784049459210033089 1818783290821754926 14952103257186286893 15878267386441891408 963776709735748802 508648493440805502 2121510526791660853 13795660240268004192 6754360755924791284 8899199780396243652 5971876179138943948 1446323435318138435 8140815290235478615 5788251355739499238 760874942117192706 415097812937999621 3374240357897003468 10115439164798566159 1480212237259160887 14194578428667645205 6630059917959697084 14929820634719511677 14539866787999887477 3127458455037476595 8249272445696585812 5063947305561325862 6511282655126899155 7306035474781736016 9416259552178612575 8275323760091003218 8339670480548080727 15633374378597747774 3465449894910018833 2279549118528370608 8360062610910813904 7452206345084462097 4346392010025853868 4715163054442832273 2652691061053797633 9357840753474499619 10429040928651335432 11968091554497892591 6224016800365280311 17368031712314455518 15067924860062081600 7442807146637340252 13864922198246253774 16339323565811791890 5973139591010761910 11978646261327308935 5371490365570191702 13133877208317573103 5884127677794370963 3966805670882413995 7910478459252159535 13921089022658882177 228483377805278347 4120901253731521831 53178564061907104 4025093186434259922 12511067957774312878 9318832032745611278 813083370055950227 10215516685260067554 10314629121330997211 14974990527893701938 223
next_genome_id: 10000
next_species_id: 37
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [1, 9, 14], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 6, 7], [1, 5, 9], [1, 6, 12], [2, 6, 10], [3, 5, 8], [4, 5, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5102241432453782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07886170526822311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02403194535601655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5074604071686344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3381135617326116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6253048511908561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7568663989909843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.899312419675346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9562108104620352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.372694552759485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6391894680776106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.727560424737193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4010281850522126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2535320159501278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69500139357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6968976134234488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3725074848812062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.447608591906504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2404486324369406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08272232384839362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.039596171286194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4360844493340749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8912540549961574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46772568282736965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3770910842887907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1050541136794063, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9050564893407467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6608556981508883, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.318666211695498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4045125136144296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26682769014903795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11511999304506637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.637732839530773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0500201673177757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825886930447724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6322555686012705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8734221856302244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1505399997103403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4277686244542864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2115426496068609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8547575809629924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7931812596188669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5844770559107446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35920745878622196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3871948355037858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.01671237375053622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7079779874487198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9610925153911243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0882529917578696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3312621059349119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.119369963722748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029032743715321496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69500139357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08900959924347174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3725074848812062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.447608591906504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19427560634977056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8338287363431516, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6517989365872882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3753402471280047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7830586522520666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479600330915571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4102011504739722, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5223062754540924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.886174884045758, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4506057641467688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04382488502771678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.312106295793287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6334276374606069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.025671595199977942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1073586057974198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48907082207182717, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6463931056528898, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6943566510480434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35920745878622196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12460207862524197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7798235221531042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.096660820570382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.552664056478426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8451430069279783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.047372244962973487, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2213213330437656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7175299967341451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17569387593362742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6055632510365072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5907929634665399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2710336960556947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6113179272872147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08272232384839362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20462452291827227, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4184631207817632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14069075329067426, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6943566510480434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7931812596188669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003162336626533091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7298367556178147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.051443658439895956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479600330915571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9487656789919592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7843055017725546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4163373284776438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0010794851970486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35864431791414575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08206006681649725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.930563860754261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2988159772511054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.035688607311038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4010281850522126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0279539116854797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.276853741999947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1798937072330865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6560820570757863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2468946634319715, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.447608591906504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.769879395590789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07477972981198233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2177667505691967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.938562904657233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9747278371994894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.651463633251546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10094297665044566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.2883929568811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1729418662918807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.096413906694086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.69469262268431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.487710722013233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.494415856586649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6714818946205328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.606264051909689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7097204316423156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9786450516855063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48091768554118497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.81889878236967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.927146396687662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12460207862524197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20918425017847309, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0028537649383052477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23825698037247456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3545549807814647, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1729418662918807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3240180962242728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2615613753617194, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2825455877735545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5052510426000988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1950980674968007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48919284910437594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6328114072528204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6389434164352674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.051855915945658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5863342887202685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.651463633251546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6403675795420789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5632594012742467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18349960986917602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.539223749590883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8380004295465708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.045572283208504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6403675795420789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5422149911529832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1729418662918807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35882309710117744, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6252370027372095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.606264051909689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2646142614205764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8019707890074911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416390078323117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25729531051064547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6750658819544855, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8706514271736394, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.219003753384992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3725074848812062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.447608591906504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8798924926441485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8400390745451546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.632169725942052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3793518980498718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9956379612678115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4783130551630346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.728855742112355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.087885827913589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14754864901349918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4275508097804385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4924487849679722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234246569823506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.552664056478426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.431448171616539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.262793118477051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.794907899318821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5152497236758977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7408050880646848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474863269309045, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3601412243697141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5710723432138134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.276853741999947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7378241328737489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3932519936180615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4380651562302577, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.487278742818301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1729418662918807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08037130621147498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16148396855094704, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7545249511089915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7383585120637239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5378428735078042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0861720308800242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8145299049470986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30115964537858675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.234566189127451, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9697075067272238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6403675795420789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9839472487991858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.552664056478426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0283943375718527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479600330915571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35882309710117744, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2834041005418027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5312422259735103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6693439595459719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18351201910793724, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4781202852875585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4850372494536748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2461913226970684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09353092105855754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479600330915571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32990155598695936, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49268900005334926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2932265973639138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.552664056478426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.914943388604334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.381653269076311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6296968932407632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2877723108388073, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7486505476100132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8857110745636945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6968976134234488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.312233654895921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0165630409462179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13003887271027015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08272232384839362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9237506840868424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5210911459066245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1540833934257969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.375780767126115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10377715075407745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8375819612189663, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0219076785168182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04938386779202328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846354910586326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4214657887286033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.479600330915571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6294068078358164, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9062826906356611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69500139357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6968976134234488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3770496778265113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33138378865160584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4739679896449007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4010281850522126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42976920263367346, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5943977973700392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5454784469111825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.850594200906489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6388420793084202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30546057011904626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13301948050810708, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6363991691926514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6968976134234488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.359670485485099, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5380742691582534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1337458583878472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9632406744531465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1477345452339249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12288390839123733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10712266512768931, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9147008797935837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44784075054066225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05909534677959033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.368769396659248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2723400934456564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.927811590398044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6223527307811574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4319325000561639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8990709268112479, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7338719899950525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4935488725602415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8339259317189562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3641087996962641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0082030788626684, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0658663755085902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2151052906102922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232083692544006, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0460863509905471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6024514394600395, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.48110538676129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5898247412971234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.393479986677088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7745917468682089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4133605803490088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7295553061155091, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1987533056759867, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5737572196765888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.927811590398044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1330307806179616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18021939765400385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0642012583649936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46781592587109333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1260455880722642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.635946569607631, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.007542430435751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8678310325110146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9252580301919684, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.929704457625853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.927811590398044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.390033142260958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4138906689210922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1104758392056593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8055328168512914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.098149632352186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3391133885676104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7479362438683532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2904932915446162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5311695574210995, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9678098461115583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4797727503082743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6957902529398257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34136849333535646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0117716090444842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38020132424782016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.635589784961492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3848404827909774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7225032068538425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3216083619972683, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7077055559293768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.026221050125513068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3020563547814237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6514929220716954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8029360605487984, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0965549860352028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05967421517644422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3252105127221827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4295700091371495, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8867377022377807, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.967104723335111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.033090053867668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7853343625085842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0399126087382062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.048938710521697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2455804896309024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.182757138701896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42445944912080824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.619706509485714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.017514836277474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3279350163966694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3855452198255538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8589339250723211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.957798748394487, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43677900290431065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6605186310113157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6662582824174896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6822553992183333, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4648463376417566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.927811590398044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.708376177308914, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.923054879542859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11225261843779255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5000885392914014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5897419011643599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2888218099735762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39687796295530764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5473282390158154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6390787551999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4546975850841274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4665690997501606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0761614998998008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0004510696030244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39062493162098244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.760865121553615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41784707956092576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9544282353287599, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9047077777766783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8689159089716293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.711131695312653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3052017518833705, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47130851819926317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5668786128634196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2116351538106862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9808130033980936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03335554359620213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.941754189726616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6772425966834248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5494779638658092, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.486429458569447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7735282546362103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1980184052835354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19294282905085014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974624699621552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.797834354041111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.447778043122277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7669631858842711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3536721964517686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.743494936183564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.378947356788221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33870890903009876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.267285115811426, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3526874081784395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5571835651940882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6473623477239391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4422804042186848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6753096627522375, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9930, 9931, 9932, 9933, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9956, 9957, 9958, 9959, 9960, 9961]
    representative:
      id: 9873
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8300047975007352, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.590142138409987, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7824984699141156, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.11189110553713605, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.7036011166844625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6035776624575998, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08723537379862978, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3585693469444624, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.27151557864331927, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6860699572085218, enabled: true}
  - id: 28
    best_fitness: 10
    last_improved: 83
    created: 81
    members: [9910, 9934, 9988]
    representative:
      id: 9830
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.7015585919946155, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5736562458659759, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2813223450200903, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5602740946628726, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.330218761911836, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5231298250767062, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2433452590988623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7513197778231573, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5935369204917387, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3856393200005848, enabled: true}
  - id: 31
    best_fitness: 10
    last_improved: 89
    created: 87
    members: [9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9846
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.13240012313876, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.93192057352632, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5090749852471181, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4591693198893543, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6460026526637561, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4475941319128101, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.927811590398044, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.34698699119817566, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.952901280243357, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.439144714523742, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9900, 9919, 9929, 9946, 9955]
    representative:
      id: 9900
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0044977916328435, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8919346709493381, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5118741457776832, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6166551007257719, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.791356665240931, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7791047299226906, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7695744000871039, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.4126993099824405, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8419245689113108, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.13546621546469073, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 454
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7870498339806433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4980904701632968, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0751414148236227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4582981000291668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0250765404844115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8135625522024099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05233403038330464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9334583143358572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8733959523153118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4462341427302648, enabled: true}
history:
  - [0, 7.53880945178501, 0.13728207377037682, 0.8306153569235436, 0, 93, 1, 6, 10, 0]
  - [1, 7.53880945178501, 0.1546872073938183, 0.8241908909799092, 0, 100, 1, 6, 10, 0]
  - [2, 8.484733244378376, 0.6818900071535415, 1.567696194556361, 0, 292, 1, 6, 10, 0]
  - [3, 9.188629305582104, 1.4745180824423343, 2.21905262801363, 0, 350, 1, 6, 10, 0]
  - [4, 10, 1.9920982066597994, 2.680164445945755, 0, 454, 1, 6, 10, 0]
  - [5, 10, 2.076197395250803, 2.5093503653817426, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.9756107667624647, 2.462770759449106, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.440333853833043, 2.6709803652418085, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.204059713927986, 2.3802445116179096, 0, 800, 2, 6, 10, 0]
  - [9, 10, 2.6998415497180206, 2.521959821958786, 0, 900, 2, 6, 10, 0]
  - [10, 10, 2.5493221383477005, 2.5187477024097773, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.8994154504111853, 2.5743100689392806, 0, 1100, 2, 6, 10, 0]
  - [12, 10, 2.3369364501591887, 2.53544433092758, 0, 1200, 2, 6, 10.01, 0.01]
  - [13, 10, 2.1502825367152854, 2.4115869814084765, 0, 1300, 2, 6, 9.93, 0.03]
  - [14, 10, 3.0466349314613366, 2.8743351723653565, 0, 1400, 2, 6, 9.85, 0.02]
  - [15, 10, 2.2893236362182177, 2.6238271612623008, 0, 1500, 3, 6, 9.56, 0]
  - [16, 10, 2.359117852267034, 2.6899189243379786, 0, 1600, 3, 6, 9.57, 0]
  - [17, 10, 2.4055856861502947, 2.978208154642161, 0, 1700, 2, 6, 9.22, 0]
  - [18, 10, 2.091062254602189, 2.854165548952677, 0, 1800, 2, 6, 9.32, 0]
  - [19, 10, 2.24983352690305, 2.5476543794874638, 0, 1900, 4, 6, 9.28, 0]
  - [20, 10, 2.2302755701962083, 2.3742338426221936, 0, 2000, 3, 6, 9.47, 0]
  - [21, 10, 2.1537281969216253, 2.5170285990071184, 0, 2100, 4, 6, 9.4, 0]
  - [22, 10, 2.6581497090641624, 2.795256129208347, 0, 2200, 3, 6, 9.54, 0]
  - [23, 10, 2.004118508289139, 2.6428638836339946, 0, 2300, 4, 6, 9.33, 0]
  - [24, 10, 2.3995789007218846, 2.6920763423550724, 0, 2400, 4, 6, 9.42, 0]
  - [25, 10, 2.570265028982943, 3.0292420865268372, 0, 2500, 3, 6, 9.36, 0]
  - [26, 10, 2.2369538131781366, 2.5718193153439484, 0, 2600, 3, 6, 9.75, 0]
  - [27, 10, 3.2537981213230633, 3.3078287838367944, 0, 2700, 3, 6, 9.77, 0]
  - [28, 10, 3.079586172160467, 3.238006352065164, 0, 2800, 3, 6, 9.85, 0]
  - [29, 10, 2.4203954370075365, 3.0563932384801413, 0, 2900, 3, 6, 9.97, 0]
  - [30, 10, 2.997675848683718, 3.2024507343278974, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 2.964435709896559, 3.4458989220332055, 0, 3100, 1, 6, 10.01, 0.01]
  - [32, 10, 3.069730731069322, 3.3183795133662066, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 2.687815399501009, 2.9876148043500637, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 2.4196902078204636, 2.742857520961824, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.1731880918848634, 2.7260446122377675, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 2.489348620185139, 3.168242681643137, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 2.46507198037358, 2.3844644822803827, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.240442118722782, 2.569550758944247, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.3613159321325905, 2.785937354900203, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.7566001030393052, 2.291251658011816, 0, 4000, 1, 6, 10.01, 0.01]
  - [41, 10, 2.1543526717370893, 2.427346409767703, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 2.2424475907967576, 2.8139554610052473, 0, 4200, 2, 6, 10, 0]
  - [43, 10, 2.594674377816422, 2.971927545864521, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.3029951950175143, 2.881359725890954, 0, 4400, 3, 6, 10, 0]
  - [45, 10, 2.4703111252077252, 2.916432121890365, 0, 4500, 2, 6, 10, 0]
  - [46, 10, 2.0374106144997577, 2.5151645215015246, 0, 4600, 2, 6, 10.01, 0.01]
  - [47, 10, 2.2801646581066604, 2.2905169925476816, 0, 4700, 2, 6, 10, 0]
  - [48, 10, 2.358733569114944, 2.568073859935624, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 2.7598443517812354, 2.931178063373268, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 2.601032775549795, 2.9084526416414658, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.5184878340085124, 2.5211156029699424, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.4659631067884984, 2.752868187389092, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.6225083398158398, 3.033816638081481, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 2.533538043124641, 2.8536792662489856, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.174717178223493, 2.697017325371277, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 2.2768463360146054, 2.3844056217887535, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.415966830320483, 2.7683698764488844, 0, 5705, 2, 6, 10, 0]
  - [58, 10, 2.3946083352352487, 2.9374853591674355, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 2.2229299062973213, 2.950160840467082, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 2.254188746808564, 2.716710236771306, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 2.564365424807724, 3.057822195579133, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 2.522576141070814, 2.9646742551613134, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 2.323000411648272, 2.9089052240692155, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.395992477921409, 2.7353147402641618, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.827375060607533, 3.2520530203357274, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 2.1742304764543046, 2.8312748549468894, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 2.5927763332537155, 3.1198795087241247, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 2.872915161239793, 3.298797165083188, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.642589213800127, 3.173616609438086, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 10, 2.777138763001343, 2.951326224376616, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 2.9506892289589968, 3.1976524393530106, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 2.2521425961385364, 2.9475449038178105, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 2.377375294192677, 2.9859636038992456, 0, 7300, 4, 6, 10, 0]
  - [74, 10, 2.179387369810539, 2.7054648356128617, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 2.34000020031318, 3.016122694103335, 0, 7500, 2, 6, 10, 0]
  - [76, 10, 2.774591490308843, 3.24822253643984, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 2.5033759384122036, 2.9766867892602122, 0, 7700, 3, 6, 10, 0]
  - [78, 10, 2.012954405941099, 2.7240115094332586, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.870862434244787, 2.272821533372601, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 2.1415570049215833, 2.6947746156164913, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.9464267670410575, 2.599986618537723, 0, 8100, 3, 6, 10, 0]
  - [82, 10, 2.4057723538458795, 2.6492603443636917, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 2.361953657012611, 2.7589947497211256, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 2.3719245454917184, 2.862163744311923, 0, 8400, 3, 6, 10, 0]
  - [85, 10, 2.9044618879653155, 3.3856370181023476, 0, 8500, 3, 6, 10, 0]
  - [86, 10, 2.804257698268425, 3.3875394684007945, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 10, 2.6609489680595213, 3.388298226345013, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 3.505089660898217, 3.5780820212678717, 0, 8800, 4, 6, 10, 0]
  - [89, 10, 3.5558298537913604, 3.82262774477487, 0, 8900, 4, 6, 10, 0]
  - [90, 10, 3.1914876610427534, 3.960291985283095, 0, 9000, 4, 6, 10, 0]
  - [91, 10, 2.9847739038576435, 3.532468048787177, 0, 9100, 5, 6, 10.01, 0.01]
  - [92, 10, 3.271752334498068, 3.7434466937041675, 0, 9200, 5, 6, 10, 0]
  - [93, 10, 3.61391077146213, 4.036379077862982, 0, 9300, 4, 6, 10.01, 0.01]
  - [94, 10, 3.594701425423878, 3.612485004938767, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.207837246163134, 3.5865630344378445, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 3.7242866008037105, 3.735019624416558, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 3.682619699571077, 3.447255827240378, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 3.378673893266111, 3.7098705430653287, 0, 9800, 3, 6, 10, 0]
# checksum fnv1a64 618b7d51cd2e9d1d
