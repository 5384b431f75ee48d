taugait_checkpoint: 1
generation: 100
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

rng: 3785246193699168300 16098664387042024798 12257651872249387828 14445276011314518348 11387322303215413650 2945488910633403786 8519411804935683119 13713520372900853704 12759851536541747941 4520976987463563727 2325553353497967564 6723016170074244697 6703117489917827476 249934363956206476 8903648608531324760 14292887076255363093 12606690389623632689 16354370384249769273 8408659692542963650 14643157076015782845 2341245881075799669 5550959075803649083 1274138039519860110 16454697210436599752 6508697572385794687 450112969083063851 5032762342699625023 7036314041316327233 16490676725762241107 817470977130790606 8852432069014556831 16293134452864630080 10358417795613102518 15295061096616096581 5205376076899349325 3188950221412106360 8846242238395173024 6880756950121772805 6365538917366881987 16801516138123530448 5935648492894316188 12510902676109904036 3512070117995889213 12781000393757554873 3274138053969305624 5668891796330007834 3183534927448104902 6930564239896305770 5353169856653703458 15668460653432079105 7648396271187281957 17241115126910178193 15717488632275487524 13215109577122294353 5124162701754262527 16135586242461976617 18329007388201422140 13085848448337412430 3077685709483511527 11395968530918161328 9169726007758514488 29416663923132478 6588850097109765553 14592264272697266806 11655669913694657676 7961056431541101214 12505954278712740325 1106893636527264895 18026883820125354221 12771094266161706274 3941225077467905836 7321503956051423467 16689751070958817481 6764672375733929968 10216821557035056370 1505466555777896191 8347689609960681291 7899481281890991364 16130193759609499793 10240250750113064196 7629021029225098709 11461337327265178915 5891162511427609423 17353599299916044352 7727119939853966926 12888173515062894169 4799633217330765639 8818537805988218376 11645149851151719141 12251569940741924625 10524806428608396044 6318531878287858428 3437616137884232323 16912927523612529309 2968469611453900849 3655347174593350201 11969416624473031846 4327419012242517708 7837059200007121284 6644724863224264511 14044108469031695145 12620526603821452201 13586792018847090974 14039716275901071079 15072100303544296688 7693460692205716161 16634172773111936375 2609065985082706559 1797300216237124532 16171345764379251039 2394894456169590487 8284123978764235592 5014624320714584832 10818527966142368 14485103697371604874 1727683638629171585 9499086051800538632 6641295256641706826 15012814632526769797 15768416604415987891 17942306695919714387 17862182500367555008 8237856124657907067 16903501923636684756 8450852714180047164 4315846056118475955 17268461034095149197 2810626812013490477 4075985384726568525 10775793861077414748 16653141313272107826 14110833593063299892 14690960146564992138 15283229505368860584 6864598332815072937 3147207352689965273 1578264764928643922 8590716449261540721 4535029603575620233 5848246992345531088 14555172114514097591 16448222840768104906 10008209192108070463 3907623017331905086 10056898994998670349 11312229465111573510 1570294509189460506 4469273836495566368 8227896842795949793 2879864044557470913 12046252990840685140 5676938300460630590 13637203130892300455 9929905472822456407 12838565589430169063 3942538208428636199 7075715729065301678 15319948196836154713 16173370311399523988 1074399519428398725 5276545934361553693 17016704014613776210 16837756547323185969 8589509440794178084 15083964219816163068 5204282818013062795 2072018359767613820 15415928205292162363 5006339716150473655 14712338453583051943 11337269875788652912 4366121289306862865 3678270842644054720 9664876296183830753 7406385829893681204 3172252552030077255 13146313680131325655 2357597172204950012 1333866397947845355 15147858318174009723 12621199818045410206 197918491937906402 14290649482794727088 2484992779208932992 3200387138713933317 1226358430618430165 1056117355864501093 13487031539556961636 17930984763896645628 9215886654242859938 5073127182827189886 8330088127953278568 3247324813804307450 16980846494052439912 16815354942702079163 41092619548926022 16046361620460311271 2037639791855824817 11107383852345603355 9549569558801847727 16233814982400471828 18319273266541250840 16038543067037603098 11021566655802662256 619833103921715877 7367011724430387182 3080370121988858268 13524026866250458073 16318052023430447117 3479407561310378850 15042817339068599420 14929455680896568172 9730663948360635175 3898007195367498726 6015059599561352722 3931635708130352815 15193091156314423261 18373363954179477907 9196005921478531609 11697798908163620519 15378004034699772400 8390176358270860249 16207282104592591397 8959124142439877166 14038192258715845578 17608446874758462814 8903657608837024058 667003677587660304 8130558555614128528 5787635220853736114 6594787127143742821 3052050799528067064 18252304508803064659 16086952632325351062 4093865894418168632 9643296819221106521 2508115967888898853 13574338564611856599 10649926232375665223 17098964987257621469 11407420785041736782 12667926712430028163 16074159287421131349 12836435753225084547 5176165689772876191 12486345016400032636 15946764840476868558 1979570305318324020 1397361727072409484 15987128492834302218 6132191528234077672 5596729308231887682 3740863430142391940 18191697061849410785 16872845400865558617 4328139611999731103 4816010560904216439 15300216491199016337 5508398686650798980 6510283744280894551 17268832713187321839 3862536218274227982 12562823910770804420 18098960217580959920 16535693729117810583 12039444539430879772 13673682404925751346 15889840547553327373 15190295962245218361 8701844070286224138 2254218445037280986 6207807926652997250 16293726726641575697 15992952379911965649 9179223051688665403 913048111533276272 1225455107712521014 3720690494422720748 18425993803500174445 16338233836738390000 3298748220198494199 11696364405494761782 11615083088131107332 17256377880842559209 12034348294758977813 17806067115945565781 8990014733798112646 11729779531420305646 16098599379797377848 1386596505868642109 4857122052816620511 4250046189629923379 7865372630793746309 15943376424399070309 12511260980283825759 3240159243417362638 7578576640545187452 15040917263719416998 4060031108682870285 17742674639195252605 4359245059812202404 16582297222106009437 8539703337580421950 2250856441339394724 5551514949722002559 10794172086411489954 9071450294287397974 18021722109609104851 5749620980112377924 17946677684442418014 4035605141273374600 1001770961048987697 190
next_genome_id: 10100
next_species_id: 119
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 15, 32], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 5, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27], [13, 8, 29], [14, 8, 31], [15, 8, 33]]
  splits: [[0, 8, 14], [1, 6, 10], [1, 8, 15], [2, 5, 9], [3, 7, 12], [3, 8, 13], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3479712526600454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3361866357733083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7372869677498051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.022160015291758317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3902307165031588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9078470048916505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5402304057675297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36171695036464935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.468838465454366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4761325644085854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.457614933206854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.812618997254633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3361866357733083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9030985768266755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16828534147631913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9281818433302099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4929588762208116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5645218139475332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.380292806762382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38909996812500636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14715515227761755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.468838465454366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5192306187785773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 10003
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2128572141334428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16828534147631913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.088299213374654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4477163448380326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.404018303260603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5874847933470265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.083488106132591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3025041827504222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8259445753448806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20591113098826636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07862034642364851, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3276045842348521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6373188252026182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1574761974313803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.233843481668096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.276760394164706, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9118156852258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3025041827504222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0216655142943196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09204689117025294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09825513743052727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5775300585632324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.233843481668096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.276760394164706, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2935654218713238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1593950891912839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3361866357733083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021095631322372244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.217124579697393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44610820317525035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21211069200032284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5135571480394474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2423095216271571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14715515227761755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45767112535695587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8779007733750772, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 10007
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5058157790446327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4898875079906725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1587519170627454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6033088057302171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.016454062619523535, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09395383866005527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1325890896374955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5448246388156217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23110789259566966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.767821694815253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4105620985052307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6718665238347761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290249924838979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0724514366775912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35532994370579274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4436954519118412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2775915295637394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4481925144737007, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3025041827504222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14860135862600155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.076453992937681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09204689117025294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.66411978113819, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0532640003059868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021740602829896663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.160352020100417, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.254836077805477, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8096272516438128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8762362619755257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.021095631322372244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6263171566542316, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09204689117025294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4436954519118412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22544292428666135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.276760394164706, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0603904890531555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35327145246932457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4274348154383074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4912194675417558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6489989897670356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.578670047481874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9215025541676475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6741764999782509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0308309647583678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23110789259566966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46784749924747393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02302100944436042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6718665238347761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8096272516438128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0724514366775912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.030505914533481282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5835319829989387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.329171984186642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0366010927820524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.041082889986062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.31097969318292096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3836555896478115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.056193369540705085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5674517842867246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.371639431206288, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0647221823451838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6998164474172153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.530949442770861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.800273893154723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.961601727480794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4350700170846218, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021740602829896663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5488329368064813, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3255086982957647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7514246979008947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.414609516647924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012206753164235862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10333809049734427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0308309647583678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3798630180358136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3049461262432468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28095545587799803, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.8773787966433084, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6252611826076728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11065483347417582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4599550741882953, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3273844925218978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2511613736593956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7821808939880327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6309225937101048, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04809154274021822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02302100944436042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5785435884671364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1913806576390273, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15917324279002693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3025041827504222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2108654675157844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6793750185960553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21005922688418188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09204689117025294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0049459364845723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5683122295068919, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.021740602829896663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.551066353662065, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.213983614351797, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.123790465777417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33255943309498315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5562851568370566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.02946742956731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5086325550301147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.634265095208675, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0724514366775912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2245121116574267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4683984848359536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7065585619481238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2991455398973294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0308309647583678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.026636492677095003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5726766704421786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4979242221594689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17242093773016526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7939527619767415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0308309647583678, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.0385942719563785, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4902359204116715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8477058603925641, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27209197570887644, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8072074488418283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6305760390041011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.229312514856673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8250344638861622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6140245957486933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3478472343693668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6135197561200196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5645218139475332, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.5881450756325712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23846099811208704, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14715515227761755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.943501352382819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1345971292423087, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23784823618422335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21677362404008815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3361866357733083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5499454418864888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0005923591731156752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9030985768266755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9281818433302099, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19942107280313492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47820641660990093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.380292806762382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3444382183769178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.468838465454366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6742638231238627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4921384462732126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.135313748961294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635324806845964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4669937539682911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11980436920629213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0916007201395066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.252245202096437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076500723608583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.380292806762382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.690552447547506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38909996812500636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23784806464470487, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02302100944436042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27574414576134026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.943501352382819, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2158051439448037, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190838512289581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5706806806059059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9244054659143086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7444459870711897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2649972335911233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.609920031626583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10392244746569063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7371661246282466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.649193410158461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3424045904432089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1516838775439293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5436981121335828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.011171042570331524, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5265622442653421, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.151996090738555, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6087546973588276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.985733171301751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3781816318076376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7938367949336307, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5996535400549723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5874318441507231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5330123911600952, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8071239891678705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.312123738884746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8409108732574762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7809087470945224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9691108985382244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1594997745626847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432521016587016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.869080704377692, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.893262133777058, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1720019789097689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.973887444380255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3612147414271575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7444459870711897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2649972335911233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10392244746569063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6910759580613677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5802699581132187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3819703715263658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2562312588953124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.473193263295087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5436981121335828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2254266987150584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9098580454521485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34144731764937214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1285884358059985, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6334111875631505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48030200739493045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722041599807922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.682279438644389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5436981121335828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8616596166382273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6849734189875996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.012164552525040895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6879960080739729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.151996090738555, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8831725115445794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3612147414271575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15159840022764626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2649972335911233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2218429899323201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9691108985382244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7273342736441781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.765131717067563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.559876906048893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9247539695291003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7091330865407105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.556914305987324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3612147414271575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.792772412029632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7444459870711897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2649972335911233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1335422117989298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4475093353781092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9691108985382244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.525357387250468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5654487677604698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5356041222399024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08532944807443898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.545733527150492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3960221271791687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44126580948137534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6139268512412727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7578673112730154, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48678565553706754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3406903078236194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.270937370919847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4105770121353501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7598054629568172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7973920457865948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9529529952138265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9952414423061395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8524211780155837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08371701909910817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.036119640246632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5202868626269155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7265821553335512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0508344631144464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4929313403724316, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4958265372354969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.164244715435637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6483476951561506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7545120722984118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2806108157189842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5919984491481276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5712155404430135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9985539711483984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3104317626361059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.321967186724687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07512448180098069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9037060369566319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20976814043906944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.628893707732683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8227133058139522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.109563014565345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48101845542033056, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8265743418466734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.831509342203097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7799400152567793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.647661597037016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8719188859263365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3517899507036709, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5866396531839262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.9188792570817172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.274755981254023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7452860704413613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1996583294897512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9312939751542535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9006698634754466, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8227133058139522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7223960978082244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5248253806155262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.931882897992575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10273777818503727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8808073610168248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.44323474357081905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13028692813309423, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.919619222296382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.596947507593804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7880305141431628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7223960978082244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5248253806155262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7112884770642078, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7407321823846873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4578662048683805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4517884350739125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0387699665407453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2573544340481988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7092010380983436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5525464032313137, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3334718781467152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8227133058139522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1618684877464571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4468267898641622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10304848056137228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7990265366517575, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1828393624806679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1315794170574507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38703789475801786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2982936364727329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7584888833899276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7261416805713278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.904085490159348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.57183105614194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6677739786269056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5538976692816031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7261416805713278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35928745171373644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1996583294897512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37034437712247115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.231375215577118, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6926922056642397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3821533135699786, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9041197861957264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20785453811051635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2727982162796532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.074866675353338, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.149223675163265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39870303577836164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20686601241109237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38703789475801786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3596699161303873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.028884649092467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7223960978082244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5248253806155262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6321769311655068, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11524521987649389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05904763877943875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2454174264594084, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.028884649092467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2034042572732075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07943807903320277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7542432574403661, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.142841364758945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9637826137524057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15255089566162666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2908218267345013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1206240215057703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8524997614670489, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1152028752035776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27556925488765677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7707350571547795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8457495217314932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6980011138427649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5923169416087635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3372281531376644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.891320099052061, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7261416805713278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5811580737638951, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4181710345889416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25377887441492253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.077246116752362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7261416805713278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.57811520522318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.008773100703736603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7452860704413613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3872610656683406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7491981773180956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1996583294897512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42773379857065863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.266719027472556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8770840380008518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7630094224814058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.109563014565345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5248253806155262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.227520715905113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0703100980189897, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2908218267345013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6318344361718395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2980280009287737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1495729855535443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9433969626049739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22679001417625372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8300627871577121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2109800493798869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0382446498950918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.205865499972459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.45898831206273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.927979400651864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38703789475801786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2982936364727329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.372245466772412, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6628972590866667, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0920441454966259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1967976799537683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8227133058139522, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.109563014565345, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.931882897992575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4005131727433177, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5590093681803545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.26121909872281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9427912950705062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.657181647193345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7282168308849042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8644801337627106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5783078404188144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4780882658153709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.359820356027107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2209778792644363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2387890921284319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3388142603928259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2232621143622161, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.622587072972454, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8278485316411652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37726779972216473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13900165105314147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.256636425371334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0488574864216906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5359875913215102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6309631265497613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.203840368695105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2995206518778089, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8764230939098565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.543974168972035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08910713193234832, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8473072043347718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4256500078508083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6354778631346067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0753077379775835, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.637748394913965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.654043802986289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7014890756693481, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0924270695052556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.719370673085256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3767389546209137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.246002060360182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5735965127044802, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9385460203092713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29950551986240415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.418274364122392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3531451964818846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.770261587286022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1215951056456244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7415846267336423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1748688835403003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2593790364086188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2856801245765117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5427616860593568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2624403356026313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8653966859945684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3305223118277249, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31848805441959677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.574342735556428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9856398383226481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6317708520097736, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19488429101161575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5376617967712883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.461627580558003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.888565030817271, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3535239946396731, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7502225048808184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39956033199692215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19488429101161575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6730286408272239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8292346408441312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1667827589448212, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06226719552195953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6446344596502487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11517702585944045, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17684017196388754, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0924270695052556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1215951056456244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2352499830919328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.859264020419272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6948495572678516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03157598877131962, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31737013906310474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3800631860691857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.015064999949768204, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9927608904523506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.480182800219504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6334455134908972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7437473525847204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20042394174743372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31737013906310474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2288408289285635, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5783041092185028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2548673818372662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07714823055433517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6198922726081454, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6677075565163035, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5238090041457835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.745558638193236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21092135467764878, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5575645801387754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4020562219465202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2871384822879095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5693018840609143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0131374869267065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32335036469297096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1349661802162267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24381575458473526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8002642162936349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36888348870302423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3366942731204778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3603082615895899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.663458117085061, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5606324562840792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1215951056456244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7415846267336423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2386513063653097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13520196284565436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11819511071470232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14576219300063573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5537760547971621, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.448328845381892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34038676116145933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2624403356026313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9099086412596767, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5533625789576034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5401973889237084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8730162092106412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5882742814306575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5177180453252281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5798583125876922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19152724848629293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1480556718364887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9986719714109176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.444754204308131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6910688654712502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16261149975623101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45153171402631154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5699785548553573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5702192654184344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8002642162936349, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.213925055210056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6253558217012447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3603082615895899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.081395278240977, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8942435086926868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036196061962495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46024394567554183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.930794862516306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.630676960072578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239177040269958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2127168306477047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3647180859426833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1782195060154423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06948832442646533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16113219340435248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871719162505427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6464448396889257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.033470755962877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6432058174150129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10800366049799823, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2441463255295417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46024394567554183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.4209978268871835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8944646404610082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4052923900963776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0458840830172913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871719162505427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.498795812768952, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5789857945060624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6129786380943083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02420830252880979, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6445501040867798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7337720096986728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5181807482546086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871719162505427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2205019350500701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8436607198570762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3150172267592268, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10800366049799823, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4794176186281245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.324775898126159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0537963647619444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34185012095130823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6128306511901731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8666865635237107, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8909516861592974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10800366049799823, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3079088214161607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2706738017583776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6747034162716463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9123782000849381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5346370755214918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24472863558723557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42979209326817974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3403573250327101, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9929245304506569, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7203150762751435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7241392555618253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14853387808178808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42021670789084126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35518277808940685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9196911657202738, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.500117444427246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20952843483593203, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9834115159893289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4067479761034773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22887285564360738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9530303869599672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15179120222561487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0102511433215822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8676094284621987, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0936419102653665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9980505769726842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.74603842087567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04385651561814591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.865277254969559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7429177394988966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6633849729083099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0936419102653665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0456655387488414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017088001044496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5004555659618863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7641802850161468, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158060561579778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2862089143585536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.882869383470866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0936419102653665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4903691964233416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.6805842051268804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38430415741698565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6589748211486954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.025315889791530988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8606390901323455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.022680652059188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0992647209062818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0595224479278322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09679438354166214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0477766196405889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21437749135558104, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.434422945847754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718741219932147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32320831229322794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.016847309317591, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.027422582715369948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.785306043265508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8528339854564776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.571553513733818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.575928493841063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7150483227694728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9808068285485685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871719162505427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.504373226234019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8909516861592974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158060561579778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10800366049799823, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7600193167072504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8766527047905919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3059755247061728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06782053609817429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14853387808178808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18961096434435798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8224354477882572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3715173653309552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7277377541076979, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.500117444427246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.822634701281788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11163856324146354, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3059755247061728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14853387808178808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9485550429080349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5818927049894621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.500117444427246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239177040269958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4749381005901764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8727984622099205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2415782059318523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8962549975865435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4182601941186843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12916958567128267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16192763346174066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5818927049894621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1108785242618247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18798524532805388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.0708771815982985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7979706136199736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4685764024958057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036196061962495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46024394567554183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7619308597295613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0316879234639657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04291447358470568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6338376148541394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8610531863579008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4766443375034197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5874108821902545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.121814077701734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4903691964233416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19710038029034554, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158060561579778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9311241677325923, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4933423984271599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.990729669037984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4844736661118745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3328834028736964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7427262315567197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0537963647619444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26217512809510585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.232115393593125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.700186610306314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3669039539794974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239177040269958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39594668901142227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6065581981300854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10906358992160459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2700036672424286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18553544774985675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21717017707955238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3770119715678197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1583154010218488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9875677026358315, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2848145069133953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31027933752163595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.320718930069752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.389165623891253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05486321880510614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2862089143585536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.710959950069977, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.790739737574357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.538129262066193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.798205515853002, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4224561070317703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.639107407648366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5769744261654146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.14134309192789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31707415538698885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.431784790081969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9353385018624989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8942435086926868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.022572839974771552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6091404246738055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003222756578512176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9166201352662662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06234405338316634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.930794862516306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.630676960072578, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.239177040269958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8199928725400704, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8714023802454434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7792278738672465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40190122998264627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.102776498033183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5838892333343935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8934460500736316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3301855907660518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6069322232847617, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6836285671199687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6258017890454977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0936419102653665, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5727830270859366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12062500871842657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6036196061962495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46024394567554183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7011548184431728, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3773940049853033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.930794862516306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.677099095249076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21642974237198503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4696605520750963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2862089143585536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6093252281890923, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.285282574038264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0193519172533503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.708134296082404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14853387808178808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2565164445622188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0571477671260616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638829299290484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5402661266226486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21644958237515805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.334462925729213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.00958153238526415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3809463790411436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47599210820600407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13042361846396172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.437185580723299, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22683585777851323, enabled: true}
species:
  - id: 3
    best_fitness: 10
    last_improved: 5
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.13495873435449834, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3156994153438957, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.219977799989145, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6292676332868227, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3814835773657769, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1127976600255243, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3962162849431348, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5325591495697058, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1281585420849672, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1685577376148863, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.09520306879533, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.42172320946876596, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.06159168837871981, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0816510632536816, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7555022051734287, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4825404418836703, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.455488751579454, enabled: true}
  - id: 93
    best_fitness: 10
    last_improved: 87
    created: 67
    members: [10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4959817052257076, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08051455895194032, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2308443541281418, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7954685091997497, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1849219039523575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1770285425529878, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.37313658874019456, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5108519031734842, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3457769153114905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07343859175220983, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4787956834748612, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.636642101707434, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1439729334206925, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.2004692993266968, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6595122099252558, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.653957514889994, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.25730744127304184, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.18613088467171737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.539171849748736, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.510317149444848, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 92
    created: 82
    members: [10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.26847008455768584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9374958230299459, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3429445632610837, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.7408746051308106, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.754878213681142, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.20412448417818052, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1559374562096691, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6323600805841623, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8329290365064579, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.738341758776664, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.4830922377028757, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9095669876720659, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5897170260566247, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9292241442807365, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3807286629120803, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1638291702475031, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9984611402849382, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.11478459566374552, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.544228289174151, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0218553825633163, enabled: true}
  - id: 109
    best_fitness: 8.286470955318672
    last_improved: 93
    created: 87
    members: [10058, 10059, 10060, 10061, 10062, 10064, 10065, 10066, 10067, 10068, 10070, 10071, 10072]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0924270695052556, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1215951056456244, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7415846267336423, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3319451646561276, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.059834792841154893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08050652588849838, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07974100783994231, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.07448460813316227, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08339198160756106, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.3074436967844463, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4005796225314906, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.49492543040448134, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6466454229845132, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5463201289235546, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1800699405145602, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5175363562541091, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.31737013906310474, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1697036820381541, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2260924315024877, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 99
    created: 90
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9981
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5166642816236582, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.191798072014383, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -4.115312195778297, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.9728376941949943, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7825545313976661, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4100024643048879, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5496068105506453, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8033008327088611, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3199877457451992, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1318498118584923, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3761918762212417, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6057669259850842, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.713682269853847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.8792548254578185, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0315101153137778, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5344104379605263, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2916193450887108, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9848803451482504, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3136872641646742, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5849905345448836, enabled: true}
  - id: 117
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10008]
    representative:
      id: 10008
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7614201666469955, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7515217199761771, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4290249924838979, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0724514366775912, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.35532994370579274, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3681772877895, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.07984231399063169, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2635963324953886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7229840711482391, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.39115121286632293, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4436954519118412, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.47648318022294656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7275105878930386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.771402111561866, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.16811040776050534, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.13812118797481587, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.295942708249471, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.01174571614419917, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2775915295637394, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4481925144737007, enabled: true}
  - id: 118
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10063, 10069]
    representative:
      id: 10063
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9758122700063473, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0544250813193843, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7024382857411966, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7614052380032863, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8076911964041913, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.574342735556428, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3977766913318871, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4334454334929707, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5747618805369251, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9856398383226481, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2068887139305331, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4329287054778517, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7069538984917705, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6317708520097736, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.19488429101161575, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5376617967712883, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6501411446561789, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5203785597788377, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.461627580558003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.888565030817271, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 295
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4208138500745642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25313945333688637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3480296052568682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5115355104113213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3045914855170131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5897269452873901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9373755868045746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.015872332834976688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44889918633705583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48311435505136147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5670902458938152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8526994052800432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4996945930405473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7077678136492588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.371300242308954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3047064447301684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8962577375330993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5230805472821626, enabled: true}
history:
  - [0, 0.21086995552248972, 0.002271110888016543, 0.02100567921290847, 0, 88, 4, 6, 20, 0]
  - [1, 0.6554820994566741, 0.012987018415597615, 0.07742433297788599, 0, 130, 5, 6, 20, 0]
  - [2, 10, 0.16967841111568038, 1.077122652526994, 0, 295, 5, 6, 20, 0]
  - [3, 10, 0.30151888970735147, 1.369013491108586, 0, 300, 3, 6, 20, 0]
  - [4, 10, 0.4884557127179469, 1.6445589317509888, 0, 400, 4, 6, 20, 0]
  - [5, 10, 0.8615161692761825, 2.255915189491749, 0, 500, 3, 6, 20, 0]
  - [6, 10, 0.7983238303413885, 1.913180762468422, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.9864899907598368, 2.3001618969979276, 0, 700, 3, 6, 20, 0]
  - [8, 10, 1.5689744419138376, 2.417223438088517, 0, 800, 6, 6, 20, 0]
  - [9, 10, 1.5099157474706566, 2.4054407152970803, 0, 900, 5, 6, 20.01, 0.01]
  - [10, 10, 1.352237620163256, 2.2206709309426933, 0, 1000, 5, 6, 20.01, 0.01]
  - [11, 10, 1.2397258918715452, 2.336168694738823, 0, 1100, 8, 6, 20.07, 0.06]
  - [12, 10, 1.4269646663033617, 2.551138225408236, 0, 1200, 9, 6, 20.09, 0.07]
  - [13, 10, 2.071779357378378, 2.8773743682260022, 0, 1300, 6, 6, 20.04, 0.02]
  - [14, 10, 1.6042112229997487, 2.526216408160496, 0, 1416, 7, 6, 20, 0]
  - [15, 10, 1.5649810528165224, 2.4860720590431513, 0, 1524, 7, 6, 20, 0]
  - [16, 10, 1.6956110281328869, 2.495090178281737, 0, 1631, 6, 6, 20, 0]
  - [17, 10, 1.644447010532261, 2.6788725883275704, 0, 1721, 7, 6, 20, 0]
  - [18, 10, 1.413849014869925, 2.1547402611740307, 0, 1800, 6, 6, 20, 0]
  - [19, 10, 1.9412384394847557, 2.617821961489657, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.763707864862428, 2.48919979454425, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 2.318433847991665, 3.0084789188356704, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 2.197661383733522, 2.7986794673519664, 0, 2200, 7, 6, 20.01, 0.01]
  - [23, 10, 2.0836024928095886, 3.2166104864550813, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.4268268571721356, 2.6240834137124827, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.8854340830486798, 2.752552597692711, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 2.071339662712466, 2.7068057568228947, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 2.0234144713493563, 2.8303942014407832, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 2.1770481782869813, 3.0534610252083603, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.7104865984997857, 2.5328593241380983, 0, 2900, 5, 6, 20, 0]
  - [30, 10, 1.702108164804238, 2.734927433117472, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.621336617518353, 2.702395699767641, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.872043230076912, 2.8833680914064286, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 1.4181074804304732, 2.48620530664192, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.9167458467820708, 2.6004601603583826, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.1214601429871407, 3.0275757617735835, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.5420938016639574, 2.3746280209347304, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 1.924197309624975, 2.8572388443205234, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.7666205779666706, 2.727041919203665, 0, 3800, 10, 6, 20, 0]
  - [39, 10, 1.9562652506366915, 3.0126421039149047, 0, 3926, 11, 6, 20, 0]
  - [40, 10, 2.1681615216860877, 3.0080658039361925, 0, 4017, 9, 6, 20, 0]
  - [41, 10, 1.9737935005515796, 2.971548563086265, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 2.2081707049265145, 3.0273403226643327, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 1.546191300623825, 2.7532281579117437, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.819714799060824, 2.8727400095219253, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.0738248822838927, 3.0478506987539933, 0, 4500, 11, 6, 20, 0]
  - [46, 10, 2.9730503423387837, 3.293213244903753, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 2.705864955465502, 3.4088996295379843, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 2.368668404905568, 3.310953676007422, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.3249627164413544, 3.236871252423395, 0, 4900, 11, 6, 20, 0]
  - [50, 10, 2.9436064379314555, 3.448899514283372, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.585815480057505, 3.2126629502044404, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 3.1249470866183713, 3.5798921430281956, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 2.5693657555289344, 3.2615356641705575, 0, 5300, 10, 6, 20.01, 0.01]
  - [54, 10, 2.7889143054051573, 3.2365198159625477, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 2.91142294674154, 3.3069681450008224, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.9335230556487426, 3.5102645282166596, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.258598220101865, 3.234470702422603, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.6855001169232278, 3.213499138355264, 0, 5800, 8, 6, 20, 0]
  - [59, 10, 2.552866854080354, 3.347806787265694, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 2.805325199396006, 3.3718023133482116, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.5833790624203656, 3.3584232420054203, 0, 6100, 9, 6, 20, 0]
  - [62, 10, 2.066179438676536, 2.7993813862264685, 0, 6200, 5, 6, 20.01, 0.01]
  - [63, 10, 1.7298887373423835, 2.6087690446988177, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 2.541732836108642, 2.7683040800025283, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.1063579710565525, 2.74868318822801, 0, 6500, 11, 6, 20, 0]
  - [66, 10, 1.92222538571431, 2.7408404311046235, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.7909437751498802, 2.643852052950248, 0, 6700, 9, 6, 20, 0]
  - [68, 10, 2.0400197797617934, 2.707570210887247, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.565433986131048, 3.0294993750207526, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 2.447765503809861, 3.018099836851155, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 2.2194320131528085, 3.053905677853912, 0, 7100, 8, 6, 20, 0]
  - [72, 10, 2.58688377896563, 3.0102688360098435, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.8647204788303104, 2.6519163779489574, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.419685571154836, 2.7906691328849487, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.3741886220111494, 3.140940822225497, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.9792681089761308, 2.965242784571773, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7686778463790267, 2.938133634455812, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.9689171398892982, 2.795832030895105, 0, 7800, 6, 6, 20.01, 0.01]
  - [79, 10, 1.6760478034372306, 2.7838750413907474, 0, 7900, 8, 6, 20, 0]
  - [80, 10, 2.193652644188094, 3.1815443272828023, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 2.2781564098201064, 3.033375883280877, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.8048735780954264, 2.721051626869765, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7405412802315754, 2.8586915321315995, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.136067711575834, 3.2409486258811993, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 2.0273516688837763, 3.020801426124202, 0, 8500, 8, 6, 20.01, 0.01]
  - [86, 10, 1.886816484175308, 2.830311053629804, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.1738758555401088, 3.1295241118782577, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 2.748238146771429, 3.432991925798349, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.565253307509044, 2.6958704936459115, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 1.9604274863789934, 2.9715707016184245, 0, 9000, 10, 6, 20, 0]
  - [91, 10, 1.6974211617777342, 2.7800266595035352, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.995212686143079, 2.9084435652356158, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.5088798254372078, 3.456069726544607, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 2.0438000078211784, 3.0585155877562493, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.4777999301989975, 3.2053536758580297, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.7193946069591777, 2.7112097261842387, 0, 9600, 8, 6, 20, 0]
  - [97, 10, 2.065501921153945, 3.002744525953804, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.4024785745200754, 3.0792977274043265, 0, 9800, 5, 6, 20, 0]
  - [99, 10, 2.058560313393732, 2.9263247458819412, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 991af38d678d101a
