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

rng: 5198506987662101514 10798128843959400163 10355209527221804029 12047442093235552390 6971942150751170219 5558129497253374731 2239329239975718670 17249266677792057275 15721874982603868095 17389426559429373919 9196373842741438507 4804726191816570041 13541688478378961657 2411453122408199850 8446711333757104378 18188276147449285099 8634042582549250325 12888899698300373472 13293966452642870757 3027576733753708056 277112268976044640 10986141407024172743 9654713193799105088 6758089114377244510 9360528395232184612 3215083961509747365 9158634465116535115 8864249509083332637 8783276803987913806 17327639578339303765 12013492467562531144 12454779350656372214 9891941955770498394 15854614399457658870 16951408966995102646 16822189204293677796 4261645617287562506 10871075814502730938 11144910582833681312 802622714450796410 12149935897252675219 8464324839372488853 3783525989460450430 12594474250923236698 7775587410074170085 16493401523546738572 5493367745218745979 16706266484861249840 1885414116599243852 8698144299164628422 3719825303705867826 1959319403686999546 8166062440080323560 17623833241802763100 5661497768202640778 11889508170197376563 7401180486086762984 7943759280073972146 12320651061711428455 16414971511254355202 4682248554800896349 402069267406541397 14050821211792654822 5689584171833528420 17339672296183509248 6448772984167719399 17723688734216193355 14802666726463662234 833411136045223165 5281886898750625879 9111270494303456702 16505307762441559680 3886775204490729247 11363392893761445137 1780040479613041208 10832551304704699221 2716575536272486256 11259188578126116270 18149315997288901429 15367249167478534823 5235884491794731723 17149957567825655420 10557182706843083866 17039660567771740025 16975572266872607651 14503069420865218064 11849256441183198207 15070484944578773739 6059293292217902460 4141262998411034039 9576780637329955838 416871099053941341 15338229771433262587 12488616629458164744 7974242161372337488 11240332515566445029 15961962966948616002 2133055143145441917 13677239265422096952 4756023628114150844 7389496384784893811 15221557248432225760 14612518162864624896 4147202968719080893 10146102156660834013 17363773545972350734 10077474157556837945 14556887926978191181 16371943223899218050 10854851092356320761 6896939724297283787 14110118161763811787 17802224813225425250 9996289911660838199 12570179120795496895 12510289136613814242 8368873903879662390 10684043513719463997 12998815183688372543 9908172522400615206 18395941081393703904 16406414607258310071 190078336870493173 3691437710585461754 16249167216772511604 7482659182780842993 10656924843388376283 4670635690032004503 9980284121869893126 4174131924222886926 5404636161287386807 14032083800092960161 5742633780377480928 9052487416599244142 4150863689336807589 6640979821408617586 1076592839667288665 1315376391988463854 17187760700533243208 4258844251414097180 12517883988860654307 9893774977159767965 15172041404209972348 14429628189735844513 14061178506945314210 4153373843349199537 12042480217599654133 14191903793422852098 10947627020196182237 7864747863579382197 4012243379435999376 4698386170367201555 12488963483593346592 8080505021807241997 14663476233679975795 17873173537260805499 18258029543000451054 17380529387130251972 10451301544989883106 2667193470856746644 2130567356819802670 12246322736852733782 4189820174230197381 9433627144005066324 16270035189018814953 11126433199506116799 16955210848192261998 13361457888871855187 15406804568327897701 9880527768423083064 3396364953982225569 10062893747467451818 11090523944191999007 11566969056054508818 12327447071297712673 9015355176086762893 5461271765447119289 13967231529296626582 12598958778499278152 9853733801367981860 9806833589119569235 10865319259558258613 11970300477779699103 8246059745106374046 1302113480209113799 1084416692204039260 13256582278323592747 310647411276670704 15417365310797355619 14071023971559707807 14465498917066362881 7644328057789059990 11953840547730315759 12133072212690064653 4407257701267565904 17639946042802778081 12515546966938983394 1622405548065441004 16511390439201821430 10126136848288236507 13925997345219805386 14191014273263844435 4499188457574948084 6826398194249335616 5621722980016112045 13988969077589681330 18373286069291212805 11858882248076377747 18123231115561926557 100438486277771446 8767389249974545289 16420328925926816541 1293998517006555036 10531639577549636410 1471652981722461408 8548497716143716604 10840483677900535665 8526611660972716734 11678044170231379853 4228606059515510404 3826069550092327389 13213199693038187264 11314232578236937182 16051979733262073097 15057338114060950475 480784426497684339 6348359283353865155 4169160598395457677 9213501754838192411 12933330833879202263 2808860449693038481 5519663359471057855 8574779222584117038 8828371113311860679 3365527101343228433 2285240778031381667 1655038293727138594 9452697746072506181 14626764749572293783 17359552333014905722 174199157920513637 4965236633078602354 11130810745961585876 6538083446530534290 10765740850977321466 15804732254569695925 16813434729212546671 814005347522198957 15208959458728723702 18404737341615554854 9750634058450370228 14797059527344688324 9157963037696434598 10973397138527640913 10504770165236181040 5477034444989848868 12688178856474572882 14532654014966442739 1741752395538947532 15764929962732933349 12611089789745118918 14305733336467397197 14922196215673027012 3668060960412310695 9957885820928008380 3469937759990367281 659869195737333298 15125612905014026004 16345943538135036138 8950294426810651632 5649326001355807491 3647462600316078601 6636876212147980814 13564387002276412012 9649896594662049869 13217112192605686922 9057042368912522046 79142459763239924 2425251918544188774 13161890954937038919 8560572095032636119 16515788669451414051 17435488336944789488 7914989106934861759 9604267779004195154 4692697886206015886 7461563875302836282 5190510144727763029 6664328134454339362 743508765132039226 9945869390861972831 11448393127845866088 15941697007014016757 9472894312173335400 12715052103571360560 5465266793791934 17805122407697117366 18232853783001732798 1163154394938847573 5838763561598862927 1443582007887413757 2959985832746134813 9424866771105726610 17400774443485527276 12313399251350894550 6333111256030114308 14047003018265959933 2871969665694534115 13443309403973978885 3973085019704668744 17796197392335357140 17017113140693416830 139
next_genome_id: 10000
next_species_id: 34
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 10, 16], [3, 5, 3], [3, 6, 8], [3, 11, 18], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[0, 6, 8], [1, 5, 9], [2, 6, 10], [3, 6, 11], [4, 6, 7]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.786420863599565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.16182432553081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39577254293717057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3105242698128838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4187848983555812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9000818113021857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7571763231691153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852296167854246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.287721282600464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3120436571815546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27578468928369226, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.769489590999679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02824013407141643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6438459790421199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.394047962380263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.476094332241386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03152933932709284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.370555369058987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321844839669449, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37205217582745753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1626675852253041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7504101404640848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48401509850838986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5114138701071582, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8366511839333883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9640217213504443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25756159182884664, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4978908489462106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5769416792290178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4327208765793191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3907024441804483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4953301036961487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4796748069479393, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5900258409287886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12928595847169738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6226539034890927, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36268776599063673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.288478633582156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13693096780094483, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36030289790530046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8427440963955941, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6813514340938028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.057390041817285464, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48280684669538215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8069165943825158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8086153366674119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07049889151169722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44239653960474046, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3781943296826945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9642839220621813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2014324631115705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7900129923426826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8628436752077815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5788640436890512, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2666001117220196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6119643512048474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.104727085746762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7337305933564247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5637679744042696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6915123595948207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4777077030218677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04075593820982876, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7251649449718753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.554377202175343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.507551033280234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.602910220146593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7654002535303575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3903173398453261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22863305505806192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7911726732485799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.320797129451345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30538722032146887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6490057765441093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39787254758003715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2951391146252953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46388777009371873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7147629845432297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4169955309601565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.507551033280234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2373596620715177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.965998348101196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47866531628179065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.047245482487246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8357555428140149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7699426124075593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.546214554067438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9618758188852544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.359616530797814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.198330637405679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5846480348878272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.061731486326211754, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018243502422369884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6665058487843538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47548521639261987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6162305542632293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7504101404640848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4504677384224469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.171459066368895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5064511560419731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5166585036949463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49790767934443536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3936593173037097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.233207244793442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2025113574820376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6026767831494022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2965315993654396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2686270474824017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.233207244793442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0673865616777167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6757386509316158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6890193454436837, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6895206903999294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9502105363541027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1629336630100311, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.638829288663481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.700920213686141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4202800121662744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7625583641701574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5019302167522757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5516934414871715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12001023714152514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5387976549193356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5872995442368345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5555938475615502, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7625583641701574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5555938475615502, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7426719162105517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.865382564960037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.179048428748278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9620822542920913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.016653634096815455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47548521639261987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7911726732485799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04845281537575943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30538722032146887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8826076707032249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5185551851545799, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.079698592022087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47548521639261987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6162305542632293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7504101404640848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5064511560419731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7426719162105517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.179048428748278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.828628335486465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.507551033280234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5182508740602626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3503905015704065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.179048428748278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17638965599875545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9091679134610544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02511197899518977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9780403806261082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45758135388087035, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.220219001388367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19057459951402433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4325858235791838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1483913865458346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22126882983956014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5846480348878272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13106761672224038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1742942106008805, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7142156581758203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8985234263451309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.006628850002346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.507551033280234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46741452370122055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.651764196739241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4798692914138136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04869235872372335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.730114277180682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3041982810215901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9365463257021838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04845281537575943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30538722032146887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8289757610459993, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4705693471286044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7625583641701574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4289585981852101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7775985515532922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5872995442368345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5163378756320951, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018243502422369884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6162305542632293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5064511560419731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4132903708976561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0859463871856674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4664968463406597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39030296494013594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2218194359413249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3658372163323952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7775985515532922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3321351401275394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5655447265071096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5534335783519557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5065972648058423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17023467008162185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6833157514948656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7775985515532922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11858548908655497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45050572187578536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19703743168968627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6452367790358453, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09016795196666876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5685153018626452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6304740598912116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12230376042692265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9188788091655045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11688194109606187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7128807766872531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4330206684568783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7142156581758203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.414959685953091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.465215171737062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6444620390252263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.006628850002346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3619869917424524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46741452370122055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6085610073371153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2437101964509314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22863305505806192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04845281537575943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09048128705733516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4163662075496758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19057459951402433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4325858235791838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1483913865458346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22126882983956014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5846480348878272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.251261455101948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15604477970770086, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0361525742150395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47548521639261987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.233207244793442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15777157921429308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.594881195456085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2541714693291675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660564018279631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.780849967946361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3839672694221718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06304266355346755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5659159885866056, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19366871604447766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6842909937971667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17045623281945088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03152933932709284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10403629086133065, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4805534391730514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5166585036949463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8985234263451309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3323227872673828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.304025620623536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0911187200075645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46741452370122055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7281451551844762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33142029994753003, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2817755031554356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.008067926329124, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.171459066368895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.907508855178486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7060361513699673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9249620345403167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.093947203082704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.167461507604745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2328263220428126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.489449696708516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46745677087208776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.233207244793442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3780713562428577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5233594893270007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728561888317667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19057459951402433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06328562337019161, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1483913865458346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.027264406590935097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5846480348878272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7377881383902953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.251261455101948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15604477970770086, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7142156581758203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5166585036949463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8985234263451309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0103167027642888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.006628850002346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6707681109588023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46741452370122055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7281451551844762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33142029994753003, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.081806157991351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.01523934582921782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9544282353287599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2049991627002591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47947637580455443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3180321721603776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2789408926643355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7845317917724257, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0065887134481715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4194342715182766, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2003590698010393, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276771220215691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.838064760701397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0598466792236343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0040613884086356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8191693237233401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22863305505806192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04845281537575943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30538722032146887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3516505713984583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8191693237233401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22863305505806192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7911726732485799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04845281537575943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05808245469728124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6770613091091178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.110894999198808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5500972208999442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.828628335486465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02785662285806219, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7142156581758203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6842909937971667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06812269323886025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3787187105633376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.128671093903151, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48947316975480976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2959393721126134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0930081033106005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33142029994753003, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.549261982369507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.233207244793442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6459369077080896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.540974882207609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.018243502422369884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9142157072982426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9314400166373542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072030505798377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6162305542632293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9628277501256847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1406548250505113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.073826295784985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0864896027849481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0241682585569682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3943388230937409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7775985515532922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4952588053811955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5094366536346462, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2480241644660555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4325858235791838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1483913865458346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6719952837976585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6285350286062943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.251261455101948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2873253097828574, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25715929228717715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.816584166279269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9249620345403167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0519145682829483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7637038257639602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3606967542641437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7625583641701574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.138209077928821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7566082334212365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.292547157132429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216021994745993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10851378276235385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5872995442368345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5555938475615502, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23644901791996586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.850395518044484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6081032410371803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2750267662042478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.800246260893664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4971655669767827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5872995442368345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26957358604060916, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0400018395581947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6176191250859557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.292641467193893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7281451551844762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33142029994753003, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9787581887057504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8191693237233401, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.171459066368895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23001116153818088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7707734157089796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.419288356688273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7771213204116694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5045472320919636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05502367236084907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2477377453882603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8340483425815735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16999195214359392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5140995889402772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8974241776779885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6087663861589788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.052519635088060235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0197134099942913, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9832740149581025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9957103901840554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3016336721708991, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4700943508910878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39658721226714605, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.013810579972564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014863472667834263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19057459951402433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32515240596297074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1483913865458346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2196305893652566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8033736705178811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32612223706986077, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1386153100435372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10324045684869809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5286041597589434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0043314256068824886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16829113090951608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04233766287753554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3374222604053229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49644367439788906, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.128735898411891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5711298318460822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1060233588309796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9924006164478497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.284521122576853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6842909937971667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17045623281945088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22126882983956014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7243450242408698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.616476861934897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050685061420725985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2590427667075728, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4325858235791838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22126882983956014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.171459066368895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7193530251246438, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7898922979403915, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20056479968936353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19057459951402433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7430047135251288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21840660048157823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7355549272210319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36701457670129745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.255150644480156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15604477970770086, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4396429372312636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.685660955480724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2758258987842987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07332408392323697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2928506871983877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230266421977761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2570614013239374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.232942745868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8197774453587654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8453512466066316, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.351043045105105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5805702015554607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29911392071845505, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9830120837081703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.179048428748278, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47736048562699224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7195723779258953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3234659718121742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09992056257726883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7393491445907634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2072249788718663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8289757712690843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28378587161758606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13081773484578396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1806519187532867, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2328263220428126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21458352741565057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7508625588986744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7775985515532922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36089754139871555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8784060535538964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7130390297264046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.300711730973717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06899116001326583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16829113090951608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8235645071607687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9736317465244391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6382510468263756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0759399949082409, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7142156581758203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3871885083672915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8985234263451309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3936593173037097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.006628850002346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7626836198245902, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46741452370122055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7281451551844762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5045068774603376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33142029994753003, enabled: true}
species:
  - id: 0
    best_fitness: 0.0005071590542554117
    last_improved: 73
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9919, 9920, 9923, 9924, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9810
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23644901791996586, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.164565048523351, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.813972094998253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.32863987190800276, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.0043314256068824886, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5061553240921449, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5763699527197503, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.12928595847169738, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2630352618952333, enabled: true}
  - id: 28
    best_fitness: 0
    last_improved: 91
    created: 91
    members: [9907, 9918, 9922, 9925, 9933, 9951, 9959, 9972]
    representative:
      id: 9801
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.23644901791996586, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0630221397384831, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7555020522459842, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2151415429839907, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.7746510984435258, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.14263509550126, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.34533520145282226, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6159684778954119, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.251261455101948, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5634209610503207, enabled: true}
  - id: 33
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9921]
    representative:
      id: 9867
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.43129668798447485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.989888032195314, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.11622201531665693, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6301341705455596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.828628335486465, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.507551033280234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4940673473288978, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7394532745253373, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.749190530294435, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.182415262736805, enabled: true}
champion:
  fitness: 0.0005071590542554117
  generation: 73
  genome:
    id: 7374
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
history:
  - [0, 1.0132761401164784e-118, 1.0132761401164784e-120, 1.0081970297357826e-119, 0, 2, 1, 6, 10, 0]
  - [1, 2.5918060468148113e-11, 3.3241697537686047e-13, 2.6726979137287943e-12, 0, 113, 1, 6, 10, 0]
  - [2, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 200, 1, 6, 10, 0]
  - [3, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 300, 1, 6, 10, 0]
  - [4, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 400, 2, 6, 10, 0]
  - [5, 2.5918060468148113e-11, 2.8427060250978665e-13, 2.5883584774827733e-12, 0, 500, 1, 6, 10, 0]
  - [6, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 600, 2, 6, 10, 0]
  - [7, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 700, 1, 6, 10, 0]
  - [8, 2.5918060468148113e-11, 5.183612093629623e-13, 3.628528465540744e-12, 0, 800, 2, 6, 10, 0]
  - [9, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 900, 2, 6, 10, 0]
  - [10, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1000, 1, 6, 10, 0]
  - [11, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1100, 1, 6, 10, 0]
  - [12, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1200, 2, 6, 10, 0]
  - [13, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1300, 1, 6, 10, 0]
  - [14, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1400, 2, 6, 10, 0]
  - [15, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1500, 2, 6, 10, 0]
  - [16, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1600, 2, 6, 10, 0]
  - [17, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1700, 2, 6, 10, 0]
  - [18, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1800, 2, 6, 10, 0]
  - [19, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 1900, 3, 6, 10, 0]
  - [20, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2000, 2, 6, 10, 0]
  - [21, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2100, 2, 6, 10.01, 0.01]
  - [22, 2.5918060468148113e-11, 2.5918060468148114e-13, 2.578814455997713e-12, 0, 2200, 3, 6, 10, 0]
  - [23, 1.569021861661488e-08, 1.5716136677083026e-10, 1.561133122006256e-09, 0, 2322, 1, 6, 10, 0]
  - [24, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2400, 2, 6, 10, 0]
  - [25, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2500, 1, 6, 10, 0]
  - [26, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2600, 1, 6, 10, 0]
  - [27, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2700, 1, 6, 10, 0]
  - [28, 1.569021861661488e-08, 1.5690218616623296e-10, 1.5611570408988207e-09, 0, 2800, 1, 6, 10, 0]
  - [29, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 2900, 1, 6, 10, 0]
  - [30, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3000, 1, 6, 10, 0]
  - [31, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3100, 1, 6, 10, 0]
  - [32, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3200, 1, 6, 10, 0]
  - [33, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3300, 1, 6, 10, 0]
  - [34, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3400, 1, 6, 10, 0]
  - [35, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3500, 1, 6, 10, 0]
  - [36, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3600, 1, 6, 10, 0]
  - [37, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3700, 2, 6, 10, 0]
  - [38, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3800, 2, 6, 10, 0]
  - [39, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 3900, 2, 6, 10, 0]
  - [40, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4000, 2, 6, 10, 0]
  - [41, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4100, 1, 6, 10, 0]
  - [42, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4200, 2, 6, 10, 0]
  - [43, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4300, 2, 6, 10, 0]
  - [44, 1.569021861661488e-08, 1.5690218616615262e-10, 1.5611570408988211e-09, 0, 4400, 1, 6, 10, 0]
  - [45, 1.569021861661488e-08, 1.5690218616615492e-10, 1.561157040898821e-09, 0, 4500, 1, 6, 10, 0]
  - [46, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4600, 1, 6, 10, 0]
  - [47, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4700, 1, 6, 10, 0]
  - [48, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 1.569021861661488e-08, 1.569021861661488e-10, 1.5611570408988218e-09, 0, 4900, 2, 6, 10, 0]
  - [50, 9.762350144518563e-07, 9.919252330684712e-09, 9.713093378126634e-08, 0, 5024, 2, 6, 10, 0]
  - [51, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325985e-07, 0, 5100, 1, 6, 10, 0]
  - [52, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5200, 2, 6, 10, 0]
  - [53, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5300, 2, 6, 10, 0]
  - [54, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5400, 2, 6, 10, 0]
  - [55, 9.762350144518563e-07, 9.78201923254862e-09, 9.713237782250834e-08, 0, 5500, 1, 6, 10, 0]
  - [56, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5600, 2, 6, 10, 0]
  - [57, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5700, 2, 6, 10, 0]
  - [58, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5800, 2, 6, 10, 0]
  - [59, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 5900, 1, 6, 10, 0]
  - [60, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6000, 1, 6, 10.01, 0.01]
  - [61, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6100, 1, 6, 10, 0]
  - [62, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6200, 3, 6, 10, 0]
  - [63, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6300, 1, 6, 10, 0]
  - [64, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6400, 1, 6, 10.01, 0.01]
  - [65, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6500, 1, 6, 10, 0]
  - [66, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6600, 1, 6, 10, 0]
  - [67, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 6700, 1, 6, 10, 0]
  - [68, 9.762350144518563e-07, 1.9524700289037127e-08, 1.366729020232599e-07, 0, 6800, 1, 6, 10, 0]
  - [69, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325975e-07, 0, 6900, 1, 6, 10, 0]
  - [70, 9.762350144518563e-07, 9.762350144518564e-09, 9.713415750431942e-08, 0, 7000, 1, 6, 10, 0]
  - [71, 9.762350144518563e-07, 1.9524700289037127e-08, 1.3667290202325972e-07, 0, 7100, 2, 6, 10, 0]
  - [72, 9.762350144518563e-07, 9.777148116731782e-09, 9.713278183558755e-08, 0, 7200, 2, 6, 10, 0]
  - [73, 0.0005071590542554117, 5.081367690670848e-06, 5.0460799596266546e-05, 0, 7374, 1, 6, 10, 0]
  - [74, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7400, 1, 6, 10, 0]
  - [75, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7500, 3, 6, 10.01, 0.01]
  - [76, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7600, 2, 6, 10, 0]
  - [77, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7700, 2, 6, 10, 0]
  - [78, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7800, 2, 6, 10, 0]
  - [79, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 7900, 1, 6, 10, 0]
  - [80, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8000, 2, 6, 10, 0]
  - [81, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8100, 2, 6, 10, 0]
  - [82, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8200, 1, 6, 10, 0]
  - [83, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8300, 2, 6, 10.01, 0.01]
  - [84, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8400, 2, 6, 10, 0]
  - [85, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8500, 1, 6, 10.01, 0.01]
  - [86, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8600, 1, 6, 10, 0]
  - [87, 0.0005071590542554117, 5.092897807479908e-06, 5.045999261800261e-05, 0, 8700, 1, 6, 10.01, 0.01]
  - [88, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8800, 1, 6, 10, 0]
  - [89, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 8900, 2, 6, 10, 0]
  - [90, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9000, 1, 6, 10, 0]
  - [91, 0.0005071590542554117, 5.071590542554207e-06, 5.0461688759900944e-05, 0, 9100, 2, 6, 10, 0]
  - [92, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9200, 2, 6, 10, 0]
  - [93, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9300, 2, 6, 10, 0]
  - [94, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9400, 3, 6, 10, 0]
  - [95, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9500, 4, 6, 10, 0]
  - [96, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9600, 2, 6, 10, 0]
  - [97, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9700, 3, 6, 10, 0]
  - [98, 0.0005071590542554117, 5.071590542554117e-06, 5.0461688759900964e-05, 0, 9800, 4, 6, 10, 0]
# checksum fnv1a64 042019f333484f58
