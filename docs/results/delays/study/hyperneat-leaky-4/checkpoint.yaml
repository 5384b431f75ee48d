taugait_checkpoint: 1
generation: 64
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

rng: 13231503176078811399 15938360823068946207 14952095509374565226 16210728086834989404 15970126322168467145 12126333204110122448 10408728287089711059 18179805744178971425 16101937222385119412 10625536710796360099 15438744794694031301 18437661112338115168 12367714654373220379 7388251844206566654 17861202245551691676 3162618208939718985 11641203973989958993 6666007798647967470 9557458651291554584 15147990499872099493 11941312328416068329 1846872919496064859 9872479437703705843 9930972742121883140 15580996821863152369 1581829898236736554 13844255131920182668 6161030570685857109 307183195126148571 15382222886650611112 1425251127302177266 12961519949044138210 4505763536735145354 15925540020114510405 11986261264608486594 6249152159463639937 4047655575496053952 6362858236028519568 12926834936916559718 8351432579135773028 8050885112935357227 10848961375617454209 3770361955338403181 7181926795762937774 10037541154976055580 1805058722057059678 8792350867316638710 4964015539843852455 13988675972215442492 16760482618244956201 14422492420090538115 9144943433241811661 3308704350798364931 15788422610999049640 14168432785099883605 960390798553934355 15352021886926473926 4956442964751439358 14161119737106169799 11399709150199012925 758433438355318507 13203271616727138961 4452130055323200419 12980531378143104035 2138234593101345404 18030908993482677018 13971881529833511971 15837493185249345897 13924979452950094085 3642471542293800714 10355239112321770411 10790588125196233632 4256268109914540678 15458564455237828523 15032685363173527607 15057739238566657943 6407726752851556659 66253143949278485 5819288969164399212 15512898404338744427 1465074659544937640 7321894321219428964 16718991756087548862 11311720523147381743 9626575454945160346 14526272153091521533 15468088087946189043 8816254204714941911 3550983316662439687 14830186199910368732 7320391045709616821 4158233118118485131 7327548340139256652 1080786879842407171 907003707749844524 8790420883699879516 4922078205467978548 3716913917551773574 7563894624310540089 12597562873585119664 11779385631176407559 17956140627406455913 15940753812570485248 13354439762433768163 13012301834657712847 7965687889495279500 9181307345830362243 15144427619510260171 8519796450891154224 12843538550171227839 14912399155413360678 4609653205038926540 11061287529779295804 4305905023703373646 8207763075694840993 8028480162987624962 2659529495631910373 9048266675634306807 4144702266844131875 9903381421354938845 9367186051652348793 8897360965126900080 17608887261108786470 7434354314808153358 16401158752017638886 9247603113123996570 5898711554015281110 10717702792394939427 3037882822546357412 11090168455408985497 2545271818450816652 10662609060607304033 8096788047885256632 13926056795608365695 16456612353898893437 14638284938910727385 10067180443073381183 6768562806742394126 9491270698005043331 11295345850242916679 9608819750457232546 8890480708180291365 16549461747515904673 13574018992957033613 5524069071831015608 13615571822360078371 12849273762731379334 18183603099831704926 9484015880304339847 14844670451676970 11064428210061484041 7533138732422635911 9883093608720497953 10904405617384454689 16538721734119102260 16587910269148240128 10749388489364376297 4519993153362779230 4922539695530438689 3825023512340942818 17269053125387158913 18358875640804009155 18307758835828409909 2206780852200170019 5304971477891075607 7874213642645061775 353569539059730539 12594242114339132884 2481254587680798766 9753495710241955058 12111351394399571510 10062960775779495979 3662699858198538726 9753434518754824704 16452817409270895004 10304793752099272136 9485572668166371829 15769631647391082618 10336661712017458571 14557131716862516023 16028105825201703470 15818027456030640867 10666778314817888015 12958705060017244058 3411537712064962273 6852397800344901392 2850260248132221340 18146787591412595383 14035134967009093790 838334502341939639 18359115017489662576 11165267042484373028 696620987894445798 8660044280786424923 16118949443245190586 4570064940195022502 13505533795731273769 13734705770087526444 1065173232522343903 9893945472708414838 4140963762964124162 17514053425145091254 14948429560681856556 17959720907161191306 9459216173618211794 15099111799739719201 14395802019536103117 4145269358237017680 4534238601922731446 3191911604881212919 8236034102121814661 10218861043828606930 1469482380049789588 574201617128824712 5672348652656744352 14212333112392539404 5755663683149247110 775611515809265791 12288842484201418315 2804909536844575822 4497005785954141637 18243712832583410195 780342864960190748 8862416338229692270 11309877066543994404 18271383652000926741 1307301880451192692 11361912418323172054 14245340555435684284 4128393427083818055 4472387522121906008 8598012738240787427 12094698793484733515 16135602214731835000 11545912197329605351 9914592938425725562 2943528182324266343 1098493044465654429 6155295828624654407 16419274207826446019 10463224830595599773 3706470581694332400 17899436390961299525 6438494030164095328 4300481214669470408 12477164740172897303 14956970982333453919 8114823952811080311 16514335928253008068 9217050109612231302 6150540837822525888 10709702613922240732 12407501323514872916 17877811198425154830 10715876595750128059 10229436256382928944 8301156152666774729 7399190688860513631 13174072947061676466 11965482323133340432 2275102910804521948 13849172753153050285 15614575034240543074 8022901385347168652 17118931427855677433 8849469999982955292 8132438677737927499 18319038328477135569 12679314358707504695 509624091170477667 14623626074666634262 4432099032449428903 1701296479213886885 18028512950018746101 10673397179517097487 2257538420308893317 9994949222011502531 6233743490127340985 14124677626501888442 10920220075854597349 597734955568785652 4882585341579749032 3197264033435651425 10324047635156815304 13119416446701276065 8050730562984631332 13173372509267885227 3893945899323105356 6086381491268065292 4892436715593570521 12593808317562142123 10227884949757516619 5943053599133455101 865139783021367205 1279955497012726950 6851571314094571494 14106866696471686314 11493856121179908393 4616029706687992781 7457005668742850293 4143895965271631074 7847938328181314324 3552378764775876743 5405843047566664551 13836554311116583041 11728755102450172200 1321972510968728019 15728610522454189077 13733590355386887293 8141839146965731010 16205101744313493201 3214622686715326570 305
next_genome_id: 6500
next_species_id: 18
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [2, 6, 7], [4, 5, 11]]
genomes:
  - id: 6400
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6401
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.426688742915822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.715549769706668, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8483727218828716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2163480740183767, enabled: true}
  - id: 6402
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.030076015672014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.727672837642455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.859043405983639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6403
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.970629163868422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29703059521613584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.065398675502826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 6404
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0541718306128471, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10141741332972057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.034502713991458434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.904871870567664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10013121841410155, enabled: true}
  - id: 6405
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.257468090548113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0597197707528692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9054117186516626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6788841266242606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6406
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.243300124214091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19150290392528246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.333948535944405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.970582757384427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6407
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7918053960388183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6542109283840125, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 6408
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.910689179537679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6409
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7555492163585116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7911597663831421, enabled: true}
  - id: 6410
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694814045046854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6411
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08567791925632859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1108713023149472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5936268125437492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05095653300268821, enabled: true}
  - id: 6412
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.243300124214091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5050630796260549, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6413
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.569142059074351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8934509877250247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1981443439396361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3296094090780186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6414
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4588133859746355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10757679865668468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6415
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3877230635020714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6835603588638186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1360951818503602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6416
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.854202864519528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.406503148108538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37088069753305414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4377925828991944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6417
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8503024847060034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7538396118844009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6418
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1890272299483957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.654365100508107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8645159108807958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6419
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4171777723901413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12188251351669593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6420
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3318930571519376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08737258017968763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6421
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8861183649912514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8503024847060034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7886410343684536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6422
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0961949422311204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0643387720230286, enabled: true}
  - id: 6423
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3187262322037843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6424
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2683516941867984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.712205303302712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9664352964698735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3249928415571999, enabled: true}
  - id: 6425
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.453328723333847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6426
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6427
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8503024847060034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.19764224543236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3262111640992067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6428
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3128447789397819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3459652001663083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7221328527942856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9071726087171639, enabled: true}
  - id: 6429
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6068772225900654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8332263254406954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1981443439396361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5471207514495018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6430
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28058941406473337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.926703063617148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6431
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9042355015794779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34691559406140837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0981363845688596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6432
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.569142059074351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.352337295963569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1361977924932263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8641061470148728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8711148932269084, enabled: true}
  - id: 6433
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5995121353289496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2546781472503936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1094425912386483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.511351895100561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.864368758800371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8189828288185597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6434
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.209716581015399, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9166947597123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200606338364555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6435
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10748920488763558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.719187922217277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3289715607237724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.670171752387135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.626042466961088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6436
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0836860950004088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2254447498072145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38694425533947086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6437
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.243300124214091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.027068635862297658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2375064097798298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2946446132356106, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7613430541217469, enabled: true}
  - id: 6438
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5474471211684611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 6439
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4099295687475037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.093934938957283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2398236553637454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.534672273972564, enabled: true}
  - id: 6440
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4174290311636166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47880631620461145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6753496100257644, enabled: true}
  - id: 6441
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3446242269722684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8503024847060034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2986668509873128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4544244524349534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.044320089220369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14054673667325557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2411681435091944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6442
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.569142059074351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1981443439396361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8338291760733556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5895216575258817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7527365303358502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6300421648157741, enabled: true}
  - id: 6443
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.724674107594743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6444
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0428291655697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.424639951671557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4490850172460948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2186461755765934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6445
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.500384343977173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1393097347459869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9985488504864348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7755113643762493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6446
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.316212507678837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14788832960622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3871464830706621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6447
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1114999638438388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1981443439396361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21654370850027693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0776148826941365, enabled: true}
  - id: 6448
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7281957496421974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6385175347349943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.426616121460987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6449
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5088565329059316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20557161260769907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4061080689558435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.308713172984827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38359272714841874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.291549580131981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3005642295331329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7613430541217469, enabled: true}
  - id: 6450
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8242896916571374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4662809225530755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.240774906468851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6769648697790958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29032562139888296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2051831366302377, enabled: true}
  - id: 6451
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.632001796276322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2547879844820051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2883520627977937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6246089688655914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.372105028637173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.695370620950206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.045934708874337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.243226957794838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5271900787488739, enabled: true}
  - id: 6452
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.41516690149199, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0667694064218565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.143107776877081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2526124919141854, enabled: true}
  - id: 6453
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9546974766868503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8936608014855825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15395776354520307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2638056454250052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.056094945868572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 6454
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8565199372865915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.805953161539135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7107683422578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.132052987636537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0927978153584594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6455
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.022365758094889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6364871669560697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655632444038641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.742365763738934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24572441025846026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 6456
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9112150987125545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9220940318268338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8036104380573748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5756324651096527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6940706647304404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.539495976054212, enabled: true}
  - id: 6457
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44232487814472793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5608934652297786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5883814385885953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2970584141361981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.570280927863206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09674159605762056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35469442883411534, enabled: true}
  - id: 6458
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.324798105685682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6690809981910526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849368306300228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30775525871243636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5102744826817753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.033762691860219685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.539495976054212, enabled: true}
  - id: 6459
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.126151058264674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8861889217302872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9391165329137736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5398533731359965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.935691876637877, enabled: true}
  - id: 6460
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7935978158077112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.157143259190442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7107683422578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6461
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.498977730132375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8869582873575752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4857191483233332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.649352563848673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6462
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.031561823150343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21942149206682093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4638551909158073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.335502292491203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.122848215263741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0213850654464138, enabled: true}
  - id: 6463
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322321690900992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1079607285516824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879927995635147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.793693798005389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.1188641914486785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.887838014266139, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7152577259033865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3566504579242956, enabled: true}
  - id: 6464
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.872730942427359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.73388188695822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44232487814472793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.267143520160976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750409359915079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.570280927863206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4466736773566191, enabled: true}
  - id: 6465
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.218760751086109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.880299871044013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7786522116017167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750409359915079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.132052987636537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6466
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7796211833316826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.459379048258437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4945528000729662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.039562825560554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4750409359915079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.374760572095492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5244297198065917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6467
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.160484617521745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410675313207307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.264797837712863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09048232614441026, enabled: true}
  - id: 6468
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.821327630283328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37805192198385695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7444577094101956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655632444038641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 6469
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.193666309188284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44232487814472793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.264797837712863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4638551909158073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.570280927863206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7228501938616694, enabled: true}
  - id: 6470
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322321690900992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8582390964822535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6386177627702285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879927995635147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2462242520861557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08583365503362633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8351666364740415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0720428811282363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3566504579242956, enabled: true}
  - id: 6471
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5899566813159167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9494330126742574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7443547983346571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.313452342473936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.046379047171808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8922820478190527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.86270544526601, enabled: true}
  - id: 6472
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9298325173884023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9588504948352945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7857375022935735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0927978153584594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9498899943693757, enabled: true}
  - id: 6473
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37070563196247325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.726167360774014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8471369380363262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8982908217374326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6474
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.980884688788223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5738825249795441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.805953161539135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7107683422578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.132052987636537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0927978153584594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6475
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.279562501650934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.635894540357341, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13100400810729973, enabled: true}
  - id: 6476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7379995562836066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0226317429210945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9796976415186107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655632444038641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.583263629808572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.21504091358996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4129857754325636, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.517843306875295, enabled: true}
  - id: 6477
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.493927594432592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13342304641030212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2684539727661996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6478
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1079607285516824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7263312669572612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9879927995635147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26893022856765236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6479
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.310461440646955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7686686621130603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0034500783769313426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7838816114829708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3584589517342418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2566467494862726, enabled: true}
  - id: 6480
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6309555803490663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8341377486531558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.455568580364563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805127056105169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144220452027247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 6481
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.793227610138669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4151719564054675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.091129298028502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2184580596975525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.838483958499803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9007532154840097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6482
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.270173935513399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655632444038641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4638551909158073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8616267093231922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0728766889984733, enabled: true}
  - id: 6483
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1987318149089616, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.459379048258437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7849118633021854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1187537305036255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6484
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4945528000729662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8893650847193713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0034500783769313426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2684539727661996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6235665550177135, enabled: true}
  - id: 6485
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.42905280967477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6013499687201103, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6015342315957293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.035255509069334945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.01548807441018829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8922820478190527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.539495976054212, enabled: true}
  - id: 6486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.423926001883064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13342304641030212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.726167360774014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0034500783769313426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4710359304449304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
  - id: 6487
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0201952988726988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3496108009609253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8690057103571349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6488
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5647964332217306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3261444323880753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7107683422578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5272284552354223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8596974029418163, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5326772096389416, enabled: true}
  - id: 6489
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7262186453823779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1553217457356553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.340471911488494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5065247432419201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9621584734691788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.598036002595967, enabled: true}
  - id: 6490
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7776776790902082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.241253369091735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2952957450834621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42201525007205315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9453215953117429, enabled: true}
  - id: 6491
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.775953596231724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5608417715402036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4826216663236151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.970470195941384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3575566401892454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 6492
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.378864695371603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7361062159227121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8818213735646081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3332603369889127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821239896588482, enabled: true}
  - id: 6493
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.812112791213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.459379048258437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4945528000729662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.287316585533201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4099401110564265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3145759440784909, enabled: true}
  - id: 6494
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9555926589143058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5100303332009926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44232487814472793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.026173798551851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144220452027247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7228501938616694, enabled: true}
  - id: 6495
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.203978451241655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.058492717644023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.455568580364563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4805186546563203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4194470698380828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.144220452027247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0477705302074688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09228632540603993, enabled: true}
  - id: 6496
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.842383004093501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.054479431825718, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.023332364741614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.434812074869192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9739707736539938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0034500783769313426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1962142515272898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2263031551443575, enabled: true}
  - id: 6497
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.940499662346132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5433181316812769, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8883437553989192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.299329870177072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2851814387166191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5756324651096527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8252537434144056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13036687621492396, enabled: true}
  - id: 6498
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.5404620699279015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2398865157047516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1741876673664795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4000776674402937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.782043319357429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14003418719915556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5624334891036042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9498899943693757, enabled: true}
  - id: 6499
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.322321690900992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1079607285516824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9884614882793897, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2830796913460842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.562096236310603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.970754250279879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03955303583616232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364037961004981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1892210464678064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5321729648057489, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 29
    created: 0
    members: [6400, 6401, 6402, 6403, 6404, 6405, 6406, 6407, 6408, 6409, 6410, 6411, 6412, 6413, 6414, 6415, 6416, 6417, 6418, 6419, 6420, 6421, 6422, 6423, 6424, 6425, 6426, 6427, 6428, 6429, 6430, 6431, 6432, 6433, 6434, 6435, 6436, 6437, 6438, 6439, 6440, 6441, 6442, 6443, 6444, 6445, 6446, 6447, 6448, 6449, 6450, 6451, 6452, 6453, 6454, 6462, 6467, 6474, 6479, 6488, 6494, 6498]
    representative:
      id: 6341
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2676250425562925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8581661243393641, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.025047145766990978, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3458629581167396, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.110729503043685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.0494362062085276, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.10687196007823074, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6728315800472663, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.9406301846054, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2247775193839978, enabled: true}
  - id: 12
    best_fitness: 7.741687762080728
    last_improved: 63
    created: 59
    members: [6455, 6456, 6457, 6458, 6460, 6461, 6463, 6464, 6465, 6466, 6468, 6469, 6470, 6471, 6472, 6473, 6475, 6476, 6477, 6478, 6480, 6482, 6483, 6484, 6485, 6486, 6487, 6489, 6490, 6491, 6492, 6493, 6495, 6496, 6497, 6499]
    representative:
      id: 6321
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2981534788597513, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8700023286080723, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.605760086761141, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4090200505538122, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.3387034107056315, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.250801090065618, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.06971756800216247, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.582938137347215, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.027921991088127582, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
  - id: 16
    best_fitness: 0
    last_improved: 64
    created: 64
    members: [6459]
    representative:
      id: 6459
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.126151058264674, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.85058245925548, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8861889217302872, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9391165329137736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.577204042092205, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1215211668171885, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5398533731359965, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.935691876637877, enabled: true}
  - id: 17
    best_fitness: 0
    last_improved: 64
    created: 64
    members: [6481]
    representative:
      id: 6481
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.793227610138669, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.0662876081560646, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4765707862954909, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4151719564054675, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.5442153028130665, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.091129298028502, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2184580596975525, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.838483958499803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9007532154840097, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8172742899376895, enabled: true}
champion:
  fitness: 10
  generation: 29
  genome:
    id: 2957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
history:
  - [0, 1.3598462469663368, 0.024982898226582485, 0.1755706327705922, 0, 85, 1, 6, 10, 0]
  - [1, 2.8468067175749656, 0.04240613044431091, 0.3126410292784676, 0, 145, 1, 6, 10, 0]
  - [2, 2.8468067175749656, 0.03901930158695464, 0.28936645200230504, 0, 200, 1, 6, 10, 0]
  - [3, 2.8468067175749656, 0.04107781588389772, 0.295868127026397, 0, 300, 1, 6, 10, 0]
  - [4, 2.8468067175749656, 0.03933006421731058, 0.2897099088372028, 0, 400, 1, 6, 10, 0]
  - [5, 2.8468067175749656, 0.040987940238242856, 0.2961285582533468, 0, 500, 2, 6, 10, 0]
  - [6, 2.8468067175749656, 0.05134102998004509, 0.3049666674517791, 0, 600, 1, 6, 10, 0]
  - [7, 9.999938964013511, 0.2173143535638753, 1.1746969885647525, 0, 794, 2, 6, 10, 0]
  - [8, 9.999938964013511, 0.1351940029294952, 1.0277702269925781, 0, 800, 1, 6, 10, 0]
  - [9, 9.999938964013511, 0.13739737444828948, 1.0364233016950355, 0, 900, 1, 6, 10, 0]
  - [10, 9.999938964013511, 0.14468061438003715, 1.0526882136860676, 0, 1000, 1, 6, 10, 0]
  - [11, 9.999938964013511, 0.2244139525818159, 1.1437045248611306, 0, 1100, 2, 6, 10, 0]
  - [12, 9.999938964013511, 0.20816386335839915, 1.1768556439172366, 0, 1200, 1, 6, 10, 0]
  - [13, 9.999938964013511, 0.18876416939064244, 1.0922002102515418, 0, 1300, 1, 6, 10, 0]
  - [14, 9.999938964013511, 0.22051932232072843, 1.1724519513944835, 0, 1400, 1, 6, 10, 0]
  - [15, 9.999938964013511, 0.2945881761584521, 1.2827358201428534, 0, 1500, 1, 6, 10, 0]
  - [16, 9.999938964013511, 0.4196765296124753, 1.5842238982489425, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 9.999938964013511, 0.21057643590356828, 1.1868940687924514, 0, 1700, 1, 6, 10, 0]
  - [18, 9.999938964013511, 0.12740239946791848, 1.003000477388362, 0, 1800, 1, 6, 10, 0]
  - [19, 9.999938964013511, 0.16480748321731184, 1.0584601860218563, 0, 1900, 1, 6, 10, 0]
  - [20, 9.999938964013511, 0.2096725616925569, 1.234866098058693, 0, 2000, 1, 6, 10, 0]
  - [21, 9.999938964013511, 0.18251852264578175, 1.0243896625399194, 0, 2100, 1, 6, 10, 0]
  - [22, 9.999938964013511, 0.2188767721142298, 1.1245774915980222, 0, 2200, 1, 6, 10, 0]
  - [23, 9.999938964013511, 0.3040448546841992, 1.213053505949258, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 9.999938964013511, 0.2758629564278993, 1.2625460824826726, 0, 2400, 2, 6, 10, 0]
  - [25, 9.999938964013511, 0.35871839976675846, 1.589303989564794, 0, 2500, 1, 6, 10.01, 0.01]
  - [26, 9.999938964013511, 0.33501837238868937, 1.379940045704262, 0, 2600, 1, 6, 10, 0]
  - [27, 9.999938964013511, 0.40973805440523514, 1.5575370908962274, 0, 2700, 1, 6, 10, 0]
  - [28, 9.999938964013511, 0.33963271821661833, 1.2968284137167663, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 0.28117658091923414, 1.422943095154963, 0, 2957, 1, 6, 10, 0]
  - [30, 10, 0.5115817990670876, 1.5691858499515081, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.4386364368885504, 1.7241429333500946, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 0.39790322955358776, 1.3183820051349815, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6920644375747298, 1.7315285548545485, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.6111616650653383, 1.8698941477182187, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.4999212691187088, 1.4561875913953375, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.7775712862071376, 1.8660498995373715, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7644281982055797, 1.9745415823105117, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.4209085302664747, 1.3865270137305832, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.4205819880382636, 1.3047949636485532, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 0.3872471996741514, 1.2886906262973443, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 0.6439262938803257, 1.5520680311091277, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.8412623088151728, 2.16464573052321, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 0.6515215422754312, 1.7847763931045475, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 0.6741015844304736, 1.717113392207628, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.1858538937095389, 2.3801000109184622, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.6195789151163748, 1.6302824878767053, 0, 4600, 1, 6, 10.02, 0.02]
  - [47, 10, 0.8283070001495031, 2.03819276603855, 0, 4700, 1, 6, 9.96, 0.01]
  - [48, 10, 0.9879994692522106, 2.122701071197295, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 0.7945423042067326, 1.868376586617659, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.5646197456798108, 1.553597193683771, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7293892731404619, 1.8331849344157143, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.895813766511575, 2.1855315368564714, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.7548480604028863, 1.9865488540643534, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 0.8276927583617778, 2.0721855416569976, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 0.6911129471881289, 2.001537317832303, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 0.9159648677922074, 2.0609589291738026, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 0.7161203645285487, 1.8295920827654109, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 0.7082539591264798, 1.9058759453370562, 0, 5800, 2, 6, 10, 0]
  - [59, 10, 0.8872612816863515, 2.162133120301925, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 0.703359687670504, 1.5468144869044533, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 0.553070931714258, 1.525497444005438, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 0.5201823316784565, 1.5101467089167127, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 0.6370109574271742, 1.6175922533465819, 0, 6300, 3, 6, 10, 0]
# checksum fnv1a64 de3604e22203869e
