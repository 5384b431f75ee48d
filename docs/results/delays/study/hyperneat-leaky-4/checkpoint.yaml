taugait_checkpoint: 1
generation: 97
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

rng: 4286819871505394467 16655732241657973690 2731770464417144300 7362306689224113570 2239261784975199436 4360747745300016133 477296278725623461 18300475129682657945 16762956257415415124 8426562605505769779 11900457733183219601 6249907186387635983 12868163331749561645 17306507127023806812 17824138738484917050 16972138491309180965 4500792589509315648 8895187695336846658 17371626420047466772 13503733597738848198 4476198740671448867 6521118739478423809 5027606129839499592 3820866842398942632 17680578686209932093 2591212280225896402 3487614426179597550 8162963754069387749 8953839937817630092 2515091382947383435 14625056506114632851 16734980504705878223 2353773813191644162 5825499881202470413 11175804355545948714 15674178223005305188 12050855188327458728 18051689479281435766 4248308357425621353 5516784826044367926 17140604664843782184 12387127854121301147 13502589455739684160 13364597577230911191 14978380880092507927 1041094780951332276 11628058033954280771 16078252875420051779 14633259782940712425 10420100971289012434 17051756078875329057 16949926997364725204 16617461388100827143 3089679442999206975 12850855146018165629 4547541961640105109 13590528406642544749 3587293028017641928 11752250786969015067 15885427336665192032 18275300768995838599 9062049314288307566 9475038959850597106 4921834763364107260 4103979898016409608 7649470112878935391 15496219155249343001 3830843049574864328 12400529392932395960 492506914122633761 3815859755542916744 16808642735578378881 13804409756072277201 15028681376763097380 15681984415102658782 9923010414474734164 12237235448665249681 14864022001138109148 9636911983398785655 13440707132128017363 14138124008589922977 11445086729387581388 18159021037715875181 10142606231140680355 8500295316817350505 8345453285053797199 14149667290298516114 3386189428826239643 7653019096018785461 4017783465035354336 11160540235064897356 6242801432191402757 17285853642006207808 7887177355823575738 8895456972446725317 10861779095875334361 1427600022969180226 18049221316352761970 8980765525856506463 7075205287542371655 3899956654808195959 15038753372413497349 1904091067502357341 8296614717651858059 12098845844077517728 2274197983877841637 14244144669839322770 5036458332370774454 1169442425137527264 13124475249894531338 8773772991462106880 2973475917174376500 11540076509130364184 9835067026752659906 17631510019523433435 6219859677369781142 2276411917213414889 11261891677382283596 6412288056540872726 16898046011294690167 7366987368885397947 12636124412278258529 17571356463376533174 12371338087092601499 5110225266999308367 480393905367299928 11477346486408579230 6935903756832727117 9920448647145466450 6094024322870623855 4568502804435728572 10112546216942486688 7056111407425669249 14768598819555995468 253827153661181905 11782556434232859938 258378787662094250 13894195257542757053 16605007165043804698 16457747278038272623 17847544006809329227 238575701925804306 17810371619794452419 11575504251088475127 15590847790654732400 755197869786547347 5766317670905531729 6770221338806327352 6330823081744462731 1250204986401638904 8657414288495462654 8337925513512508807 12083666378130312259 10159577565049810565 6627488604624572484 6283718345691680614 6572465497799886257 14304936445140753696 9612192922085989399 1298959799247077342 770818714899503104 10547862514815521886 1068213099734457394 14905682546163507221 2928168997291758885 11092102525302679035 15306234785424991750 9540951986665683175 10628453333797242526 13453416995324299525 16360073050617880672 16219996342753713666 6640189537749732060 6875958999618940241 8687378123378365951 9817864721222183512 15289720745965412197 15010656317680924326 13789655427571323091 16162566957930052345 17598790564407232736 4125028858837147211 16834400826031791632 1205721568798915463 16732510029628856508 2031007183705780791 112538704146408230 1798328295379604263 6105967957712873689 13160239984637077295 1958339910294097975 10205638611532235358 14024401579293129142 321744250231177137 10477527169529537975 7398221537582369855 1976569913649293752 12051589229297008728 9345791122683443633 485794843411477969 9820698489333192650 2041095893801933058 9992792580512776423 18346605950957087418 7276941178509841206 14453932360803002674 16779579209274875955 15908722127014298423 11741573482727923365 18230799558087955425 8875957433250984922 6462091778292132764 5678013725983239339 16998262732283160497 4064155975275293402 5834309983737969361 3452732369764050567 18109988501606624947 17373699340229448655 4481574426870559496 16253059837739700975 16252658413482540563 15978533677008932589 15743271264250768385 7561700351124743800 17749062187507835546 14954817708585400250 10456815211531083660 5158653334369114697 17763151075766673199 12658547239679846606 15878139502961591207 10167493146971392872 1103904851016449883 5307916640539795996 3186364026773281586 365675281790574036 14458840934459402122 7004827541687120887 16001796481830809865 17498299510322604369 7733301215573999140 9718295384100166196 10509326333011788006 16225025151603197452 17353316703781394623 17882056547517207443 8653958286363948688 1083077599789951853 548219615129832987 9840259860549683979 17549396336451747382 13655708408404871090 4855686131155032772 7415588921555858931 10278763609736763880 4472344543415878383 8531450955097360638 3501099198857078884 816709116244018154 10968110955402748349 10964849939405081091 2234972006029103648 11919459244373548948 12899400148291194968 18004216094299605742 8333208262792780489 6042131046729427232 7328089529765869014 16864414565592168946 1411944164588573845 2233280699571400682 6749489325185353902 351177876609266784 16645911257261700132 17768446741775930598 5259754456499714824 10051265707261087142 9370343028079779515 8814756540798805146 3669403849820908184 17814969299625550070 2542517578162255325 7810167960195266461 6356173886330430802 12136326093149935260 16406232537446931658 5752121506574424418 1835904788726928488 6000349476200177181 14185219579426226420 4390088450223137726 15504152417975450647 15743088828417027575 933463020526373614 8623451416803399294 5619871773949532096 11147643736580030152 14548788562271616968 8873892706093527228 2419653079273799983 3196507875117341284 17707397969233452781 13579502008805893288 17523455359625746566 6354601262845481472 9121002089502006201 10539813488854187416 14792862553577839651 13166118085694579634 1620043219471389324 12599736391559922462 164
next_genome_id: 9800
next_species_id: 21
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 10], [1, 6, 12], [2, 6, 7], [3, 6, 13], [4, 5, 11]]
genomes:
  - id: 9700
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
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9701
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.232699831689216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1735842165404033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3023900235410184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.1386910212286425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8181874089320722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4129509746406903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9702
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7285901864625215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9778644973556774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18722311018482607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9109500005790043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05482573128272403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0820892764757626, enabled: true}
  - id: 9703
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078749459887222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5674850566236447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9704
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.654196436865711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7974731400238179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2389590501028641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21880439647978545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13867783611605516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22176642833614335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9705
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
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9872518611263348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26352100699991676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8392181097043904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9706
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.024393928757272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0495970035449183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3514466170970363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7361581275294247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9739763522643864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9707
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4329991439103313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0252029994921812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6355577181902459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9708
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5784937073109284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.998862904549546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.155765490686549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9709
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6963717836493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.414477482408187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4648694574286751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9710
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0364530586344114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.250955364042603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.552210484601966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9037030776958204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.687731591247511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9423760031795745, enabled: true}
  - id: 9711
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8894791333984142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2600144771202567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.814605095621949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.883617104883115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13890828089322405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9712
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21810235822344654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9713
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
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2906204447206031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9630849747541363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9714
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2671195232749979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9010597472723765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08125980416850831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9715
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6820297130922188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078749459887222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.681100715288569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5522325651825875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9716
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.467793067311086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8330882424554634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2783293446831612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9595765143555637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6075321108183254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9717
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.43713081701441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48003853720454925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5836087808681236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3592127234768745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9321074474729032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8824926365533007, enabled: true}
  - id: 9718
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5038417256694598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1000243970292785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9719
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33125526179408504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22969297292308788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06373527617677743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.944120900533098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9720
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9382110982989338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.780444760326637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.748578994079539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7353027362284426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6023237196974196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40508247464490016, enabled: true}
  - id: 9721
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7067312234349035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.398562468122298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5919285213700043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004727127400049547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9722
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.907182015735738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7685935989385712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.222980318325057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.093627219168615, enabled: true}
  - id: 9723
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9288221524247375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1585567683975111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.597358130973762, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.077472634980754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2357252358182242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1958108098354019, enabled: true}
  - id: 9724
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5574918212607978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5060684971899763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36081385199620236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078749459887222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7653224068238387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41163855346962375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9579221323707265, enabled: true}
  - id: 9725
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.931015445996967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42474156727545276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9785204149833227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2152002900002827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2128985253416265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9726
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9694478742854947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36081385199620236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.88045168289983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.588053840484528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.158684539368812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9579221323707265, enabled: true}
  - id: 9727
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23222496246530033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5498292192062477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -6.26982256695101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.308952400321693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9728
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.356086153501131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4215996968766133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8513773179210916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3556807727017526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8433556844805308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6425264243754096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8973932876185515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9729
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8391235726916114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.663513462177526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8648814417346276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43297470255903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4833272867134836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1882114113333535, enabled: true}
  - id: 9730
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5315066240180704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7250034934578056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8461961844569619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9731
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28090686182645774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.926545146608237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.059507360227355324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5744071388351959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9732
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1734317946235988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9733
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.980464467470937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8298505907784507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8289020775390319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078749459887222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7962994230534937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07820603852861407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5571182691030776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2396404670858083, enabled: true}
  - id: 9734
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7172961203603369, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1884492002843485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2332456816494624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.838214093374906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.138377064692882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1408673517930033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5087945136346237, enabled: true}
  - id: 9735
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8341688517802933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.993781223269639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.9910722432442585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.862357086917515, enabled: true}
  - id: 9736
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.356086153501131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.595855285097201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1698564446671949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5223182674868441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.599488613604727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3298762341970707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3838423825348898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9737
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.559839809040432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3771450374074896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.131890936254582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2295906546095936, enabled: true}
  - id: 9738
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6507852381722854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1735842165404033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33870661617453574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11837931691720216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7499397328109207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06373527617677743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.414291162693853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9739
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
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.222364584498154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47419826734059534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1867059533518507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5917899467357877, enabled: true}
  - id: 9740
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8289020775390319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3803572100067156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9741
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2332456816494624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.093352120597918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1408673517930033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.266853953093678, enabled: true}
  - id: 9742
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1089443679923432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3710908083047895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2895185631844521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9743
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0770436058807995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9529008585317569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8574264117736101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3029074225139878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.442441114365799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.122004234254489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6213690001787637, enabled: true}
  - id: 9744
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9382110982989338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.941059703862158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.969694479682337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.131890936254582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6023237196974196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1408673517930033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13798163008274522, enabled: true}
  - id: 9745
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5702198962559175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9363239181759102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.079898137318674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7184944963565079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5831640189614901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9746
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9452027242314343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7408235326854782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9747
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9218064544369156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8330882424554634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2761136603960683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28243288272110356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9748
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.356086153501131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5765584571940152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9537098031641071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20786173628257476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4938744596047238, enabled: true}
  - id: 9749
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3265396023318772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.046850946265112325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8626955236723819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14683321686755002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2101761345601694, enabled: true}
  - id: 9750
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8341688517802933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.935415141067347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41163855346962375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9751
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5263974775725367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22402455593289317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07140034087096003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.310535360985831, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9752
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1233171193357463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.649001879095546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7189863596207333, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8427591830500343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2815562596950175, enabled: true}
  - id: 9753
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.359543213616909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.635571151149908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7171035510538186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.506365684242816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.413965758654842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42206675752732065, enabled: true}
  - id: 9754
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2833028981766992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4393458681500317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6231856601772154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9755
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
      - {innovation: 0, source: 0, target: 5, weight: -1.884149737773361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1272407538195672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2668749692043656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16254560019268594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9756
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5354725708124422, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7068311630049039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8407382864667399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6385873578588015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9300819991227005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10811915177836373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9757
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5782399932251145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.836117464030748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8330882424554634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.039503180061873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4849881361191824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9758
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1144537356893274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48003853720454925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.907182015735738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.229527265796599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3277181678280396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.940126696559793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9759
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7062249543183983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.028964719652584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.099200876141852, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5721899695804346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.807682203528388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6890100063460969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.584641642917219, enabled: true}
  - id: 9760
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16495461088126717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2294229496165254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39796453195562254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40132500893446593, enabled: true}
  - id: 9761
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6315295883398735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.54069981897497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3546970118400264, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9762
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8966323429306042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2669358536021376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.369781013122506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1527449409305492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.414291162693853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9763
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8002193725709627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3268247880783464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.710285454516653, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6069077723276814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9764
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0412653861966055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.836328814883418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.008341881980798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8336708404393355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5576045606640886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6517051982592664, enabled: true}
  - id: 9765
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7974731400238179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.986027240936265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8939626768970392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1572885629704293, enabled: true}
  - id: 9766
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3399073119779297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.289114990755951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3552072655013525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8111862672614416, enabled: true}
  - id: 9767
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.379409993050159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48003853720454925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.907182015735738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5916383747114815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11941425059027733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7097936487588434, enabled: true}
  - id: 9768
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2088609839104576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6760485598220145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7529540259755785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.131890936254582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7168489435853789, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5652485916236608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3095901714914844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0415263075773638, enabled: true}
  - id: 9769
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
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0760021382675067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5149536246275175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5438420407640647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3901097278087478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9770
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8780583349924214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.795345676130815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9382532241007073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.049971809003885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5474894652842264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5955965954976367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9579221323707265, enabled: true}
  - id: 9771
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4288176614009167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3853727705811945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.250955364042603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.596709669856873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9372437329092194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35369816773209695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5413268061388283, enabled: true}
  - id: 9772
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4041752348778327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6398841939190254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6822811489304839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.107898225828656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.700356356845074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9773
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3314375243188117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38964937685257317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2280709727243353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9774
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2883267211587697, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6012684128491632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.39101658150001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6300851414495783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9775
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8308583948473038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5486174977246492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.620684789277613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7361581275294247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3803609176341185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2199633577367477, enabled: true}
  - id: 9776
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6470110476857732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2239806936096183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3202434921430113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.272402991527101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.428116068732629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07140034087096003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9777
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.976806693782258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8157250982087485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.877148765146936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9433738144366566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13263252519509539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6380836490588979, enabled: true}
  - id: 9778
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07702388403751292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5069902028813569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3135947406820883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.414291162693853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9779
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8363894728029322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48003853720454925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1333520557037535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.007706837270682, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7361581275294247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3670520213509112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9734555665981275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9780
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0402619388461223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588443873999766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22261462357159556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2332456816494624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.497288325315947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7378864888547925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1408673517930033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5087945136346237, enabled: true}
  - id: 9781
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6037661466518627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22686306093307607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7882593104002265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2173806150072538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5425821590344047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
  - id: 9782
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025980116505315953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3585456384433285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6300851414495783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9783
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4039474325669974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6536533035941481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.527930405755343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33360696532607026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4476702405605437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9784
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8026435308489348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9549428192416647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.885313226388112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.221083281241961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2481319230032022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1671340539073412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1991072141313832, enabled: true}
  - id: 9785
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.205907608759414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38223315664627466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.053598133610834375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.852470710673951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.250955364042603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.763813267045882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7860099669229801, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.104235598023315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6833627766162869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9786
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7727452430036594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8431518835810612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.935415141067347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.628881284726062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6300851414495783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9787
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7974731400238179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5088729060674507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.866521994328684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07140034087096003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.055999750758445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8380823000460903, enabled: true}
  - id: 9788
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30906906468573736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4006850318957493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.445529551614127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7913673849911382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6133844184375452, enabled: true}
  - id: 9789
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611340150177018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5295123057331906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9085607421588207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9179702181427167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6062027091989464, enabled: true}
  - id: 9790
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.356086153501131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7044430673226525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47255163136748557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.521694189197172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.553165466766737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4126839055028568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3432156112499955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1221648168130414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1516853930110524, enabled: true}
  - id: 9791
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2120235252456335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9878028895828408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8206598044656775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8764759559670043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.137670737557871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3274552112016889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.280506350816311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6132617482899039, enabled: true}
  - id: 9792
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.596938585582027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2248823658000667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2349960720325641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9399851027613713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3071294885803828, enabled: true}
  - id: 9793
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.267064306399244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3249249447695772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504776184113394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.7648921625868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.71103186841079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.261515223507744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08364530119977787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5344301039055586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2261215136163834, enabled: true}
  - id: 9794
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3837015945443802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8780583349924214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6651227249496117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8443861916868123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.031567364238545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9459848546800238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0822865761967184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0215827911522095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6659101502309278, enabled: true}
  - id: 9795
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9477234845596962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3724211463543754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8544186009005523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1867707512750498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.20272473794671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8454036513021604, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5303341062913461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5127784230238315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4736959846680404, enabled: true}
  - id: 9796
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.777601741753954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2176728033378628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3319241904928195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8164381850982125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.8516346985754493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.474629174887085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3470912151714055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7194152893358755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.501373848038472, enabled: true}
  - id: 9797
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8341688517802933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.631056457369027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7499397328109207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.572774932399648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.260507844615227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0661927802926607, enabled: true}
  - id: 9798
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.122421453797121, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9699742601637741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46262338149559534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.707718155920171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13269395314772747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9410505408571952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3095901714914844, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0919098380938423, enabled: true}
  - id: 9799
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2700175507776548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.670188708016513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5673201511109278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.941059703862158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.273420670789332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.5990409713876135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43678650253819074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6023237196974196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903340749335253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5308122289210503, enabled: true}
species:
  - id: 18
    best_fitness: 10
    last_improved: 67
    created: 66
    members: [9700, 9701, 9702, 9703, 9704, 9705, 9706, 9707, 9708, 9709, 9710, 9711, 9712, 9713, 9714, 9715, 9716, 9717, 9718, 9719, 9720, 9721, 9722, 9723, 9724, 9725, 9726, 9727, 9728, 9729, 9730, 9731, 9732, 9733, 9734, 9735, 9736, 9737, 9738, 9739, 9740, 9741, 9742, 9743, 9744, 9745, 9746, 9747, 9748, 9749, 9750, 9751, 9752, 9753, 9754, 9755, 9756, 9757, 9758, 9759, 9760, 9761, 9762, 9763, 9764, 9765, 9766, 9767, 9768, 9769, 9770, 9771, 9772, 9773, 9774, 9775, 9776, 9777, 9778, 9779, 9780, 9781, 9782, 9783, 9784, 9785, 9786, 9787, 9788, 9789, 9790, 9791, 9792, 9793, 9794, 9795, 9796, 9797, 9798, 9799]
    representative:
      id: 9646
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2307858672374494, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3321535593506464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.26331377820303703, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.1651648437315636, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.4317385324909018, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.240335674148522, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5584365279249413, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.25073059420560195, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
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
  - [64, 10, 0.8742256355299506, 1.9369242595312404, 0, 6400, 4, 6, 10, 0]
  - [65, 10, 0.8849363787945986, 1.79228204488746, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 1.0560102943374545, 1.9356700574215868, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 0.9029091144956815, 1.9005334529256306, 0, 6700, 3, 6, 10, 0]
  - [68, 10, 1.5141767137727271, 2.878468737345661, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.3405010432707218, 2.784247407399142, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.2221724415833628, 2.476898586357797, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.8926395397712157, 2.9162657397354943, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.3537175295503445, 2.458063519312521, 0, 7200, 1, 6, 10, 0]
  - [73, 10, 0.8461930705026159, 1.92724710199615, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.4687766706800767, 2.7011071157379467, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.5161835448687828, 2.80452514069683, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 0.9944168757996675, 2.374524769732448, 0, 7600, 1, 6, 10, 0]
  - [77, 10, 1.0629371445162554, 2.275579673188291, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 1.4230894192109504, 2.763690357495699, 0, 7800, 1, 6, 10, 0]
  - [79, 10, 0.9982512397429147, 2.2261153638095923, 0, 7900, 2, 6, 10, 0]
  - [80, 10, 1.1404793622990579, 2.273832680189632, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.1591637428466868, 2.153803737273206, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 0.9115479468900355, 2.245554501381592, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 10, 0.8157068971779401, 1.7653261849203803, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.2604969266931922, 2.374029926266994, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.3970321486198174, 2.569717940070755, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.3715286106146605, 2.746990748782484, 0, 8600, 1, 6, 10.02, 0.02]
  - [87, 10, 1.0116560788667959, 2.03395729755959, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.036295525579587, 2.260310536612638, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 1.4893743404387054, 2.537548745030778, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.471905758012018, 2.5180284073931074, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.2229631325734898, 2.495899119016886, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3838619162024526, 2.388933252554216, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.29258452680054, 2.5776646412239135, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 1.2456489832698008, 2.4677484417708686, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.8292731260781714, 1.836684991552276, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.4622283367521454, 2.7557012890126322, 0, 9600, 1, 6, 10, 0]
# checksum fnv1a64 ab646e084ec11657
