taugait_checkpoint: 1
generation: 100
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

rng: 810147178064271535 15047211265971197665 3937292552733114756 9410514922629541514 13868878493243061335 4942245610851538411 16004115869043480802 6035824857850587136 8464908688817219038 994660570535230148 221507554418663778 630166667926907053 12908970098699005277 5563073358476795221 12169847425494143586 12352529748268922089 7610183301796494691 16946122346851460591 14611890856409140526 13336254376372552140 5205351784686283482 14385689000716553478 15521834803024069332 11586409034997147120 15811700190249354013 2322531261913841432 524901964495555820 14031254085255202689 10814169620380558468 10751358123811409661 13203083737279299341 384445371273886630 9142578129971321441 7247425254073592338 8084571533346798399 16980689074868033108 11117599346053489945 7652066837556852922 5783199743928317244 5972202002086244052 16173851671977536649 6525089963900683716 11944006131774245725 15609711453346455513 457238158118770678 17593462348209724842 12319455053496312369 13448316683375076128 16410351677859705557 2393101486160799887 9281331377927776212 14434909004879246253 385556591581810593 15088454858222031871 5694477465904733609 6280198442561523073 12290680481942233140 2841019422565643531 11547269017021389733 6029882853236308124 11894029032688578810 9907227469662148309 5284171386899026060 11159037338780326845 805519524265807844 7859326981073859927 14734464227076777700 949446307904940725 3212824891391417993 2018951091848504450 7746940399030356069 10564830838103174400 14890262117252549853 1829925565950163378 14488089286018451019 5831817764769542131 6675694213359669038 18349303271385810773 17851033490775927427 16527399012758333007 14225563553571051563 5634351631910833690 9909500140648384994 25054056761818842 7349812295448286040 760853465936913189 9844137825264474997 7373477920638299237 14845198949500602815 14386308892707310922 10641957496128176546 2874137524404181505 17812397763480641295 2516857776892594203 9707924752317671139 372139257440940217 15920454300129496380 11732782533050865187 8774581492791381444 14175553281659336690 907421494597618397 7423797596683788812 4272298914019947687 17029439505925504976 897847686559423982 1281241072105892441 13170697548789759499 12554577578108649509 13634253207162155024 17116589250622955852 17852977259135178166 15080541801098018177 1470936724836117644 13314915134521883926 18030600101013683575 14356235273680336686 12650953861966383146 17939648865963451147 8157028787406823313 13646622636309144404 13489652681698973396 9685874414129290981 13759350755988967322 12255765338168650864 5326199434340660014 17701262372571073620 16520490569876738792 7360692197611016567 16028470118552456745 1164523182729426938 5086051851663648871 85393532967994037 6946509056116763388 13125720339304578037 16731126539154162014 9341757424799857658 3070418252003871912 14387745397095177344 5142417450628112605 15980624165558342656 8554307760067960907 17387044088586267524 2136435988699889545 6894492858748827873 8524581705976398074 5012108655551469404 5502066764992697955 12533304747080322201 2982046301624221932 15356132212097571891 10695534048281546744 9328153196828474356 7526017697147420890 3957916290832351125 6942753177140099169 15841608522327437533 11531399309274499466 15462254852832030288 177404448280573578 16985482456158374695 13544370496463557971 15763316212041584606 333190356194127434 9266547801091383556 16972995731842002187 7590797261343934293 16424126463052160219 41934843390679727 3652681632044778072 7996633824139484086 8814256624781813141 8021767237129124596 9749807219016336802 14675609544489701441 17208496423990598310 7367811955207122099 13237184466515879289 9163384160293594660 5188663457326160695 14636032567984829848 14663312013138273420 14584531430352229509 6261722121082549520 9274825649571844106 3883184552587459579 9354739921208812997 6036986692584302430 6210904435290867627 2722111624389428835 4108499365673626318 11954136380083332291 7685726112253623666 10649113516117353097 6383367553288540868 15647817012398818674 10001860052949379813 5545932988661886256 5375207814315263672 4635990705734949333 13728094241143475203 3202545758159260013 5075076401381053687 8217338149637119278 10612622910446028936 3746219178189565179 16507150547731365102 9579389931763340890 14181584213055444610 16156074904275226967 17682137833176207179 6463827122573061983 11744947698131724632 15112372145036587931 9129328717298126731 2369075539948633857 197563716681951433 651388898434975647 7249592392424818036 9159484071463915612 2914650778677105591 18327972150887831536 17635682574287625894 12263491482984750756 9911962882290778911 16755634235822232144 166037204159541010 15187469709204754452 1240500524624312545 12835077169479772172 4827024569674004866 2381967808300298648 5240095706457084252 9872282829337135321 4319728903100097399 7194843121965297705 16671924472292047327 14945281608351335600 1812101643533479644 3635938871739019452 4997067396444263793 228156727724926133 17555257830890942111 9530035770804828635 15323411994542250909 10264507897189016966 8616430370320040577 16757926360798116191 4244370886318472825 113758331572777943 5090797436977176874 15271548514734947922 17593265539000346013 11742999644605471332 13424904488751844680 15867122091455824183 12707710394280240736 5822816942651947559 16982219703888884609 13356951598358390983 16532288645770815917 11872954019701715337 4105306109586948135 5999639725340311191 18160746147829023673 15144708547462510850 4271416870470748431 7693157696068457057 18417863150844046539 7668885504625426626 2427813462296457541 17431866194505268748 3393055933147130675 8506833777040117343 17669990475376064 9574325840308823923 11196944062055348889 11874226799676314210 1807835591294381503 16566002537813823615 3695818776332798513 9470732414047080067 15998955085463574884 8808446981687153378 6725251148469863565 14724689573207255862 1171134091797575468 12441781207337307592 15758574424101929470 15019933120946826324 6444841408141948503 16631581543082500671 8130828666417895664 11805589806983387091 1446100441127499738 976086690285671782 4743974188658559531 18208084625166647449 12251430052743026870 12408182137012918993 588170019538615252 7919601494559247073 16460773301731601589 17367679022918552892 11736575822030778213 15812547141902601765 4145106907699126361 15217669289286487701 7924301086695946733 18226142910765396330 12963326317822689578 13360220575317524797 1271319714242594147 250
next_genome_id: 10100
next_species_id: 53
threshold: 6
innovations:
  next_node: 16
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 15, 26], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 10, 16], [4, 14, 24], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 6, 21], [13, 5, 23], [14, 6, 25], [15, 5, 27]]
  splits: [[0, 6, 12], [1, 5, 15], [1, 6, 8], [2, 5, 9], [2, 6, 11], [3, 5, 13], [3, 6, 7], [4, 5, 10], [4, 6, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4610891017710169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4514850885057998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6747230997222369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09872836688763054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24208555951787986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13802449434828196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0467731718528777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.50254815947353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3355228817707441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9609268701405584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3914392351499405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7590034391630244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8935212438709867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.195578428887223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9329994969266151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03447089099342149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3512418145041863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7239583808553556, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.923980715773054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.843603434670696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0638160848526192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0932215975995083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3452664189966468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07120638744970005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.929215069211214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.524881735888066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.581735880805987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.819713523663953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9329994969266151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26564963769755456, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5827879186480114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8502632712735445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.819713523663953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3412441447798793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0837313669246631, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.017308563992286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8736129363671826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9552380077210414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.328835583411448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6714414624485265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09538993847236615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.502407974852374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9154893095427968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02315153419049265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1784847534531344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4407634740431722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5850112803259395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1486761001467577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1927471268744747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0670504911074229, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.499806965660995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.223128202703494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6714050607568685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12249833134682708, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0461794557456354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9609244030584757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3255976588862838, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33616999407860987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45098720419590976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9552380077210414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2399265439756021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4698537108577767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6008545591006444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6695198128564297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13232182993617903, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8950149248385247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484015954581187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.334765255837183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6387047447600345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46660795161689766, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3011878747599492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.923980715773054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08217750990521455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6861260986498889, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7824679017513929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4628720136477782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29187833704697497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7170364129001022, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631450029580545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8582946963744178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -7.492300648662627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20128738680989258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6145776661113285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.2557459701730505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4324757188832492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21793911487774248, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45098720419590976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5014774120158979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.604186516166438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5231508775505294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6008545591006444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0846334101067145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.044703437027799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.086097607813677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5943177405584612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.178388627295052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.121762585342823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12249833134682708, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3917205200013647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32741462574810204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9552380077210414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9257493820025146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.172589932541308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6714414624485265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.370200393750469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24823700025227113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3671532589657677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3908537646515003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2070281450267718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22501449875140622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4324757188832492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254129822145435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.38291887873189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1927471268744747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6708160474756782, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10037138939755819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6607340145786611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12249833134682708, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24208555951787986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13802449434828196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04809726471456399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3914392351499405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03447089099342149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04424446699282081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.923980715773054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20189923568559498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7722759959152952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.050299303172808285, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7898341623128644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0054741583541282, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.328835583411448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.322200237441113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1847013148455017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286515810923351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9552380077210414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.035066919959484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5833156907765609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5408911998507829, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2764852423731563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6330182956189462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.370200393750469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14108153343226862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26564963769755456, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0224093917505732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5298851584678573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4610891017710169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43353652247831176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2827259773454438, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.021662289742825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6871503489486401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.320047812623716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1927471268744747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24733928641922176, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.466369726281013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.784985594509115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0220944986548886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.440718592909703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7061027591070768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.370302625610712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7504667934533935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.92208713860265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.028024945787146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0527970454613595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.880524468468767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9329994969266151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.843603434670696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.135847775020971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07493878975192447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26564963769755456, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7281514512753617, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8659713419205575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24831439446388182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1311167092538719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6727216332919654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.102077906916788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3475760402172148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1327001265513699, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1607348632834886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.172589932541308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6714414624485265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6008545591006444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14108153343226862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5725059026565757, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33417763663663713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484015954581187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.5665571290828595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8503682360684319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0055448986105659515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5378516654689764, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3389795797874253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8133217016856089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5940484950232521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.4368863487111305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106251485445255, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6642934464688167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06878484469188961, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.288147595985186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7625729660914191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24208555951787986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13802449434828196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8385397658533491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.753344643393481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9790710316178677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2675701079130188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.045493322595245855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.032512052768673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9131799075259222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.710346146139431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10618134746215366, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631450029580545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.625551616424897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1978811845221309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1500153521638794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.990652203584288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6960350137935343, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0906884285662106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8582946963744178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9227691132072082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3908537646515003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.387378324677362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2070281450267718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4324757188832492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.411190176606057, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.908615032664247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.604186516166438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6338988953377567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6008545591006444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3883259009965473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254129822145435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7950869281076456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.771281393089204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.989897765590368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12074761439085269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3512418145041863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.732165207924655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.963094567684961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106251485445255, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6987057628519242, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0939673755116555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2070281450267718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.012147523852684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07818218332672267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.172589932541308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.632460430921563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.0313940533054815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14108153343226862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26564963769755456, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2079706476546854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9131799075259222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286515810923351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.440718592909703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9689823970435316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0652955763567285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6289860390531734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.032822456881928, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0841335135468473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2899287539240729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8957062903098307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1851961576075203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5827455438675913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5946792315634422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9455555639269183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.581735880805987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3787526859162165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.787106132611174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1386727963794625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25982920049820124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106251485445255, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0406286322278592, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.172589932541308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.64719978503164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.123276566446735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14108153343226862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26564963769755456, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0994750479406958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1154440338005015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3914392351499405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.260932494158011, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.639138361456122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43905014598291436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254129822145435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3452664189966468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04996831763789866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7441948135118854, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.007364446027737559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7254129822145435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8097116168405766, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -6.017860625302092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.804700841162321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7850881781792345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.639138361456122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2926994980721249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0932215975995083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2079706476546854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9865347730197627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.637516788443453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.554631473947976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04996831763789866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4905682825386066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.2000231835226565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8729913259999943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12424124558033262, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.278149216250517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10418462154106312, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.90127739767784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.192132593143404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2820064839526377, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3712061076010207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.4097746769917965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0593665434229207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4610891017710169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11281401940611763, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.625551616424897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.626419062731702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4979801648163904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5286515810923351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21719521414421805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8674075664169285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.328835583411448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421504189978345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8121382296338151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.3142437925980435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7625729660914191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8801429631619497, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8950149248385247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7244781171767296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.586421050770541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.308293476217406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1927471268744747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.017308563992286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0806200474816815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6714414624485265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15515003684213324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6395915748744134, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.639138361456122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9315706254600946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0932215975995083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3608704270239453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2068008353048563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04996831763789866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6703962093088074, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13409175135655105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5949683444097054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7625729660914191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833600460570854, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.639138361456122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9512111525407523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9521487608188286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4219207885069868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3452664189966468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.796990645952007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9085790723111721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1972641694663688, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5076514061666355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9326686177359265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28476199721443685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.461335787180649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.758310235055485, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6847176870937974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49795310231154555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3837528608668297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12249833134682708, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8950149248385247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9490159108432072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.581735880805987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6519958262008279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.510318338436947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17688358646567093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.581735880805987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3452664189966468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04996831763789866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06598297780531659, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8950149248385247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.019754869367604788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.055954985703547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3908537646515003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.938914829598456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2070281450267718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4441688469983454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33876921228839996, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6675697945937158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6774571096055385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9416015270072685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.172589932541308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7853580081415181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.370200393750469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14108153343226862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5267818499151022, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22178762443583744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7896221272083341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6121249784591054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -7.61395583622329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5949683444097054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.470619323091564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5100851733003016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1930455035779584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -7.492300648662627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0952774779773233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.990652203584288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8106485801960651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7102536030121525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6038212379118298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106251485445255, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6188723265095781, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9326686177359265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484015954581187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.938914829598456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46660795161689766, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9326686177359265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484015954581187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3355228817707441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9214350726786913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.017308563992286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6216311811528207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.817401417432606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6714414624485265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.178376701641272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.360133244863455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8361118503486494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4718568153680494, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7600393924719804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03696529654070646, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.562298830708408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9329994969266151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26297945890861363, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8950149248385247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4624236908250187, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2695048520221615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.484015954581187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6559300947865798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.673415273242051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6724562378400827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46660795161689766, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24208555951787986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13802449434828196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5326907474327498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.538742669021365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1327627142970729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.530544824756634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.702037133391137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23505997984418736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6480933380913787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.639211030361897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.049221252677933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6459698584417006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17688358646567093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0932215975995083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21478941546035812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9071655081623973, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16740609472533868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.086943663870384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7587520640353406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3355228817707441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12424124558033262, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7916839791273536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11502332283686867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2990668320885632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0074737327075556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466414204404018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.696242388608312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7260965823166434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4608270857325222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13802449434828196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2789669274537556, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.038620435635639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.631450029580545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8582946963744178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6426913264394427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5104453598493444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9042720569444219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.990652203584288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4324757188832492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3811640985869406, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9376100831571461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059975571071207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6431575631794322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.572059649704272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3076300944914752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.270449890477547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7106251485445255, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03447089099342149, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3512418145041863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0971028283238915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8619536450221735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.81023753910493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0014418859422252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.847614294502048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3279712816769238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9006214349440147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.032612513519048925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7665464692722835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4716976828531697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7041421479023854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33417763663663713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3320620319718197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46886145996500384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4610891017710169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.719728951081656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7625729660914191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09871293054061037, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7106211486497047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.701709884744575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4738477629365363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.923980715773054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.843603434670696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3513542878472111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3667588836792262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.127176302944114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4885959146213112, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12424124558033262, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24208555951787986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19035914583397673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8385397658533491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3624542470814398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.553896476268207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4597347432937857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9241075729584338, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.3914392351499405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9329994969266151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3439738892617722, enabled: true}
species:
  - id: 30
    best_fitness: 10
    last_improved: 59
    created: 59
    members: [10000, 10001, 10002, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9978
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9923555338427116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0392340944663088, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5938103821092151, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.566274887007981, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.30150616159293464, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.716744488569957, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4655004036538024, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.14605116896557946, enabled: true}
  - id: 48
    best_fitness: 10
    last_improved: 97
    created: 94
    members: [10052]
    representative:
      id: 9960
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9923555338427116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8146589813480201, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.28965544775595425, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8943844342061367, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.566274887007981, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1740220112947488, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.1413653149301819, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9115302416871189, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4655004036538024, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4342132482409446, enabled: true}
  - id: 51
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005, 10014, 10023, 10061, 10069, 10071]
    representative:
      id: 10005
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0638160848526192, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9791101910394955, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0932215975995083, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9312481229961261, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -8, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.3452664189966468, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9824489086127906, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.6228889037114502, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.07120638744970005, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.562364422924137, enabled: true}
  - id: 52
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10093]
    representative:
      id: 10093
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.631450029580545, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8582946963744178, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6426913264394427, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4472917169860677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5104453598493444, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9042720569444219, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2852817294149377, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.990652203584288, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4324757188832492, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3811640985869406, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6091705811020682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.986517187996234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2560761842902798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5449236630861648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4331170815057637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6327189786208999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.373910189717351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2207412841388338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7359355724508885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32197326556800876, enabled: true}
history:
  - [0, 1.3537014474453572e-27, 1.3537014474453573e-29, 1.3469159338011757e-28, 0, 59, 1, 6, 10, 0]
  - [1, 4.995667059705257, 0.0852497807817106, 0.605689467666026, 0, 171, 1, 6, 10, 0]
  - [2, 8.375803246125079, 0.25694246041759633, 1.0609567559854385, 0, 285, 1, 6, 10, 0]
  - [3, 9.200009277136411, 0.5514212713913602, 1.7419602106307028, 0, 382, 1, 6, 10, 0]
  - [4, 10, 1.4197974046448032, 2.350961667490271, 0, 476, 1, 6, 10, 0]
  - [5, 10, 2.2279511247925936, 2.818949457425127, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.1207817499171346, 2.28418679164868, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.1671919457168545, 2.583534010059839, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.0902725178611794, 2.6972418148951425, 0, 800, 2, 6, 10, 0]
  - [9, 10, 2.0978211042043013, 2.4877997976166486, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.4303553563031786, 2.7242972807186, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.430434513023789, 2.8464886651309618, 0, 1100, 2, 6, 10.01, 0.01]
  - [12, 10, 2.0689340565669543, 2.3610301153136564, 0, 1200, 2, 6, 10.01, 0.01]
  - [13, 10, 1.8609686303072448, 2.6074926435769976, 0, 1300, 2, 6, 10.01, 0.01]
  - [14, 10, 1.771292782150974, 2.6304074270639317, 0, 1400, 2, 6, 10, 0]
  - [15, 10, 1.8932265520197127, 2.4862882484566047, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 1.5544698745505119, 2.047203598310815, 0, 1600, 3, 6, 10, 0]
  - [17, 10, 2.171298512895193, 2.287675174688247, 0, 1700, 3, 6, 10.01, 0.01]
  - [18, 10, 2.2575470222147316, 2.3052433312545224, 0, 1800, 3, 6, 10.01, 0.01]
  - [19, 10, 2.2507011732489435, 2.9019493474212146, 0, 1900, 3, 6, 10, 0]
  - [20, 10, 2.80249774115746, 3.3308239612940667, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 2.6240412870497765, 3.153208755415461, 0, 2100, 2, 6, 10, 0]
  - [22, 10, 2.5932747153292257, 3.280712226572657, 0, 2200, 3, 6, 10, 0]
  - [23, 10, 2.5553635467251796, 2.556921615584923, 0, 2300, 2, 6, 10, 0]
  - [24, 10, 2.5756470565031124, 2.738730862175065, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 1.7255561703926567, 2.3178561210712103, 0, 2500, 4, 6, 10, 0]
  - [26, 10, 1.9435044651802196, 2.795163149644953, 0, 2603, 3, 6, 10.01, 0.01]
  - [27, 10, 1.8063141763209103, 2.148607198132037, 0, 2700, 2, 6, 10.18, 0.15]
  - [28, 10, 1.6983416608424449, 2.3226227389440943, 0, 2800, 2, 6, 10.25, 0.26]
  - [29, 10, 1.8157251514513677, 2.500704914789253, 0, 2900, 3, 6, 10.25, 0.28]
  - [30, 10, 3.4048342108272602, 3.7870529622288043, 0, 3000, 3, 6, 10.11, 0.1]
  - [31, 10, 2.702386797968754, 3.451711975290192, 0, 3100, 3, 6, 10.15, 0.13]
  - [32, 10, 1.9670313888121354, 2.5855835224830224, 0, 3200, 3, 6, 10.25, 0.24]
  - [33, 10, 3.4797597663595834, 3.5676569172325063, 0, 3300, 3, 6, 10, 0]
  - [34, 10, 3.131490870536895, 3.473540982604414, 0, 3400, 1, 6, 10.01, 0.01]
  - [35, 10, 3.5977270376566626, 3.7315530534941352, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 3.1708262139914734, 3.6222113812730274, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.47232444416736, 3.120935436000051, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 1.9379379696244132, 2.6407397337810585, 0, 3800, 3, 6, 10, 0]
  - [39, 10, 2.780878253075576, 3.1126457820094755, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 3.2499452308078194, 3.413868757476069, 0, 4000, 3, 6, 10, 0]
  - [41, 10, 3.2328493382920453, 3.441905967098403, 0, 4100, 4, 6, 10, 0]
  - [42, 10, 4.4442885386971565, 3.7577839715258956, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 3.2863480543850465, 3.9047926262569588, 0, 4300, 4, 6, 10, 0]
  - [44, 10, 3.3903245903423125, 3.620478976889094, 0, 4400, 4, 6, 10, 0]
  - [45, 10, 3.760161526854572, 3.6634689040343487, 0, 4500, 5, 6, 10, 0]
  - [46, 10, 2.40843323791505, 3.21962213170688, 0, 4600, 4, 6, 10, 0]
  - [47, 10, 2.7395054695588006, 3.5288783830380717, 0, 4700, 4, 6, 10.01, 0.01]
  - [48, 10, 2.82621772401082, 3.4568098061613974, 0, 4800, 3, 6, 10, 0]
  - [49, 10, 3.3937973558229015, 3.595215347214125, 0, 4900, 4, 6, 10, 0]
  - [50, 10, 3.3067256666305407, 3.4942007686767296, 0, 5000, 4, 6, 10, 0]
  - [51, 10, 4.1084996625537125, 3.8195819115016727, 0, 5100, 5, 6, 10, 0]
  - [52, 10, 3.2133751854553894, 3.5073890959210385, 0, 5200, 4, 6, 10, 0]
  - [53, 10, 3.1239584547275547, 3.891195369103525, 0, 5300, 5, 6, 10, 0]
  - [54, 10, 3.397313614614869, 3.8656581397117056, 0, 5400, 4, 6, 10, 0]
  - [55, 10, 3.073674123131429, 3.719789206269146, 0, 5500, 3, 6, 10, 0]
  - [56, 10, 3.2039841023543967, 3.527819621310259, 0, 5600, 4, 6, 10, 0]
  - [57, 10, 3.888852263622653, 3.7276229950286397, 0, 5700, 4, 6, 10, 0]
  - [58, 10, 3.3976830220290566, 3.7262728007221813, 0, 5800, 4, 6, 10.01, 0.01]
  - [59, 10, 3.6084991948410643, 3.727893017929603, 0, 5900, 5, 6, 10, 0]
  - [60, 10, 3.374340012087886, 3.540572542937591, 0, 6000, 4, 6, 10, 0]
  - [61, 10, 4.389535740907271, 3.9895391158542113, 0, 6100, 1, 6, 10.01, 0.01]
  - [62, 10, 4.09872230694337, 4.056783009566273, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 3.8040421030897504, 3.9457341635583343, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 3.6944345416972095, 3.7777718699286456, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 3.3605356054274473, 3.76855107885197, 0, 6500, 2, 6, 10, 0]
  - [66, 10, 3.4124830715765393, 3.655805040219755, 0, 6600, 2, 6, 10, 0]
  - [67, 10, 3.879542157581327, 3.950663427250263, 0, 6700, 2, 6, 10.02, 0.02]
  - [68, 10, 3.075709935984045, 3.5967419078514133, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 3.3623812687222596, 3.772459591928086, 0, 6900, 4, 6, 10, 0]
  - [70, 10, 2.9777448196849297, 3.4070861835108466, 0, 7000, 5, 6, 10, 0]
  - [71, 10, 2.6760591882657816, 3.269927634052556, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 2.712269475758179, 3.281544163852, 0, 7200, 5, 6, 10, 0]
  - [73, 10, 3.764144192378333, 3.5028556893033658, 0, 7300, 5, 6, 10, 0]
  - [74, 10, 4.799589903448067, 3.9443245447786346, 0, 7400, 5, 6, 10, 0]
  - [75, 10, 4.982174386745107, 4.2521643088268855, 0, 7500, 4, 6, 10, 0]
  - [76, 10, 3.9099434670160376, 3.973650653440845, 0, 7600, 5, 6, 10, 0]
  - [77, 10, 3.3939203470963633, 3.7259531233466996, 0, 7700, 5, 6, 10, 0]
  - [78, 10, 4.373573415030923, 3.988535620171111, 0, 7800, 6, 6, 10, 0]
  - [79, 10, 3.7859791081752547, 3.984550519496821, 0, 7900, 5, 6, 10, 0]
  - [80, 10, 4.119077014001577, 4.07703835866438, 0, 8000, 5, 6, 10.01, 0.01]
  - [81, 10, 5.402227806047254, 4.357759571085568, 0, 8100, 4, 6, 10.04, 0.06]
  - [82, 10, 5.138057972692454, 4.342060142178254, 0, 8200, 3, 6, 10, 0]
  - [83, 10, 5.859044855173588, 4.564981861976247, 0, 8300, 3, 6, 10, 0]
  - [84, 10, 4.667273702142112, 4.395111610036463, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 5.581347207110017, 4.529470447774697, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 5.755796212844183, 4.5776850337489625, 0, 8600, 2, 6, 10.01, 0.01]
  - [87, 10, 5.142753523835388, 4.6429804369142476, 0, 8700, 1, 6, 10.01, 0.01]
  - [88, 10, 6.158509915922861, 4.344681860035798, 0, 8800, 1, 6, 10.04, 0.04]
  - [89, 10, 6.874416268638762, 4.355384184386626, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 5.2330717294273486, 4.6472993599734895, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 5.992599419008798, 4.673486568561594, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 5.4613945019831, 4.386283143407952, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 6.291901283200515, 4.501724565379088, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 6.326713258378447, 4.4283264586314806, 0, 9400, 3, 6, 10, 0]
  - [95, 10, 4.274083128503642, 4.270097316735862, 0, 9500, 3, 6, 10, 0]
  - [96, 10, 3.9769903248519904, 4.047064136761731, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 5.051129167082169, 4.555374361576131, 0, 9700, 5, 6, 10, 0]
  - [98, 10, 6.34904769110875, 4.326879094723147, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 6.1476783934065224, 4.724765912357065, 0, 9900, 2, 6, 10, 0]
# checksum a1ef738e985fa37c
