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

rng: 9518644425615527461 7820545544872598754 13107365825624585443 850593651278134713 3652474850271333144 9721065744217013435 5351496624533572305 16769785529266364530 17289519183012601753 9288158585435233227 9273525242670697155 9480073775291894886 13021708977504540839 16557695947230115182 1798055828779999343 17550921697609039834 2535262739409838450 14630327031681577979 4435555432519246257 13389756552182979281 2017797443999448075 9895805228349552718 15021865536473665623 13011862260235612529 11264830967989944366 8084918087798959467 2303161749050702625 8621513848914550552 3263731221042090381 4068237084186985683 7659895069867914591 8056012748546613941 10078668923751060794 17242572392201744131 1945659594080050947 8726511347177978249 14636216969268889261 7721563071198241838 15035532225109514930 1397505788270361040 2290008220865406934 16888725086815751451 13620568953559191820 11052269992879973027 7722744767652947877 6045119367490524947 13185045079125120636 11501923115982412433 17887292299269001538 13670767529281100207 11643102968819015168 18098227735983630404 596146550265816668 1096234080188985265 13166369591395270535 15057256340844324846 2013728503656259989 17503933040033092784 14437652056691500184 1461039751402877206 15957414426602315616 10694010294369013923 6064299793622896230 1073957477271078727 7039317325204724808 10928828507159653677 16339823521493990589 13170663471383952215 2657324556977553561 13655919395397008034 17538701141433985090 17017827853357629329 12784088305692770719 12301209910781034761 6404477005206342857 10079800990753993198 14486990706072137546 9110952898610955315 16442076851161545610 12670312983023277711 9097203236298218755 7504790824970204518 4088260695250606123 1310298565141349952 4825750111633953759 10955216212960970344 5748952778168415966 8456232214990073857 6504084783325848527 7645970879030076741 6987155713133164374 8708242537010341696 10764983997852766270 14020348254586157763 6716091935847771066 5245960407133526512 1859802356589915168 16683001795388000161 11195193058148574646 12879072055715328487 11459069270027079487 9219136766301820605 4891567524352071620 9050614001420783614 311386118676754184 17776167989661309916 10151255019888542593 3247054713685564054 13210140218145903345 14928132710059012794 2186539097076789526 4382529861564380517 815560514890561359 7744666206667875633 3454316262686083556 8705133682021421685 7017155851196433121 6639071706548569319 15945792941023379342 7675536663151784630 5560906494519033854 2328525490178345498 14863660270528031154 8959552879031640090 6768698434176679405 15671437026708917135 16881669965373586531 15243572819209902739 10792227449878094869 7199661308602354151 1390523690777951173 99050735965990616 12247599215436276620 14054386814277219434 15898418189999098753 12442513449512056977 5809891488321781852 16154891925558816857 14610267850690741310 9084603064269240538 9343748011867305039 2440635908157652452 14538276622887481802 325872640731581511 2294538645279499068 8720479739003293368 13896748754596839795 13603034059925741442 8388310322919559762 2049258041012594358 7360369201668444756 9964151931999790672 13095420461359169626 12463298595484452388 4035375044024150389 8018664967682508445 446225580601511497 14247088048672033382 16143364538054452541 2306016828374167640 265927059895870934 11028782552573040525 13402693883300324598 7121245842293924321 2588155175814655509 1203476787380470639 17144642995176488678 6595130486284170080 3234436107829644514 12740517525550371741 14552632225816751162 14742910428893336512 9896488094865035081 6092854630507075967 17205475100194018146 12791123469571907009 13916708781258478803 5210320836917021684 5038067289782665795 10395551062471561272 10497752439249374240 13554432812308475287 12172386103904378989 11282378026843282865 6238634805360147841 2763831387091577423 10862163119716898451 10955463570010166836 5950264721337091726 14115608369790183584 17319122375554291165 16427627405748637470 16632527520414672372 16474249373821876629 14397628493042008233 14779570273961076551 7147812911567865065 13802730902332278946 5453406154537813198 9731173189579650371 5502803341330464941 8214477501723349373 12920458242200269766 16946097120932507687 12279321149288992533 5858318369020644392 10035235650720201774 12827323492289584408 419524270938906079 11644195022242297921 2867476328041335221 6364674527480008532 15751103369141880202 9451434991858576650 17097887847004273650 3730708268674428666 14945510628893037312 14973304902923389345 2117830449246564462 11325111546213396976 2137645340318667707 8756169471337901574 221865259423610838 5421472579247814244 7606707603627606206 10206143736405107039 17517778897951236449 810244362698022662 16848204045672270293 16311590549839102256 2942650372245174285 16754509022956078030 10664600473255883385 3582656887602426990 979135470787693419 1563754349919013090 6938797792832222817 13018754151155810567 2690274911821196451 4574892874252840430 15502130214072179680 4572682417356922287 1392313565091644171 5816123016809583741 8754822838441051347 5666034341902007760 9198023428867524801 14587790346261422942 9656030309245447244 13350170776151062035 11828983327571525141 4721624301154992466 11598518881083368654 13361264369744960065 8066369150840617047 11110649920288573035 6373481914451609897 17158165973545746303 17878034918089733086 8336531087045165470 11703179829597203674 9598965518351060848 14555438156283456707 3630098376603070231 16946028343063501158 10125738593419948419 2608536289870981162 1341909403796514860 2055070199663891799 7187423336752168461 12537636280845305906 12095697438471144597 14531288004110380442 7064363484772885856 9653936850653277750 5077050974801259929 16917568199559576294 14784832043992648600 15071929198279440003 17589328084527956151 6688031534262688771 14811628747452086353 12510732548372858830 9284301011709083483 5254857755563131248 13576533226892607068 11781152174826706499 8871231387151279402 17200507565997282214 16524213315464236669 6436387899092569613 14314601030911379289 9887961513917832273 18402218629891236083 1615736380357946755 16029832723849743992 11821552168984036740 8678771296837877339 12116670852055939123 11440962639600293648 18372030911101349873 11073419367063426178 3205854831522848222 16352926048174658306 4254631357353608221 3876830046505200340 16248916411115374312 3587933805738909839 12070754516682425624 4559508154621692307 4627565044131623665 11208474256033429606 10
next_genome_id: 10000
next_species_id: 116
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 8, 23], [11, 6, 25]]
  splits: [[0, 6, 9], [0, 8, 10], [2, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4212171041162511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1418135225734316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2851761591764368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1759652325928926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24398716858947933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8551210942466438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34861032881847154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7015299172695912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.487842239330131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1227771440446432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.028529062915267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31612022323636985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1285975546709055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3578758112650086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3007413458269945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2952790290274803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1823881406877677, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.167686389533663, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.412201163194871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9121020269438449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.373849027807392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19164386512436674, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21881202989767767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9900869191442225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3432783233092489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.263931851441248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0673519663698974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.585151103735948, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5035161171352598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9915765030929697, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3618310915508481, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3763975327475313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4032466182910803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9721253162326406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9643172755726891, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0095817577387867, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9077560807271712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8305117555322901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24398716858947933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7167548823097794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44036290543951423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.651977564341287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25939809841191175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5790850742489304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.942458298150778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7881118623106238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.487842239330131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05404758923266462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0386294262099356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5803155140994978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7797965214726525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4354556001729258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.423460767831376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9531769637152145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7723029629588885, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3765379917208083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4383114810508677, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8811050956357925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.88804997097155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1966877737926604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24398716858947933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5146082605011746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.100341742809889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1481735801163775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9101434643361728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3079915238553127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0710754800338784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5589935956794989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.487842239330131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.275329062502455, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1070159225756318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.018822180906945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2273994809624813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.249310492395863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18416153220262949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9122374822542123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9694107068477573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.239748509237178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4203911612812653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.5201215575188307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10089400096275969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21708393845304286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0253746606585157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0636977058666846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4722747516881964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5793759106780991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8120932976792132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.563593923174626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4851737751877059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0492555095408074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6090522110880899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2543277482954818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22130626870052184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3704006330487155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.141219625381567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8873472750110026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.6777317827418803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7123695240084087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5625051831164172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.185460507678131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.580776079455086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2131509165264787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45115180626194906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7880675057274638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1407729069523771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6788054420512741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7295380436896823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5453832780923054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6134534328602276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.655180655248593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9685629581183435, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23016637484308922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4332610128292136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8173720249464018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08372372624146585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9799200685806617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.703059819950403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.020177716199307028, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.116384223104005, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9963164382926916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.299992905306589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.153275069353347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8982787473512459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2851290009857952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05604262122472725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6941751003823102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3046224974852656, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.741804685676625, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6633197829690961, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36354201919037443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2500514601619076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.711127854856914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4555752928455874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9874273716352533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.26042970869489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1397443420466156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9704663564746083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6887153606802598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4581641871440369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46959025458484227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.544132733237563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7414642344197084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4581641871440369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46959025458484227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26728076260259126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0838226412651197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.544132733237563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7414642344197084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9684003852241387, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.348077044518399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32939186869047965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3441390692063815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7236871463929968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14128022445798188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15937846803753652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4581641871440369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217574041008282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09563350293883305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3981950003942287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9555162284013604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6684461742100586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.920044353933051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9788333153580075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.565870512359833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2818401947148266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4026000743054964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15937846803753652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9055506263401116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3550770919724053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8836426019950564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48126933010618006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5807647454268955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46959025458484227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2395967261060292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2664695434013558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0875203208132826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.544132733237563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7142402743713323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5587865520280486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4581641871440369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.889296169483827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217574041008282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5296095603459037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.281627417642228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8729757360341939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3256016534045898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.544132733237563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7414642344197084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.164736946179971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4581641871440369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4344913525748204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.956124593150639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24745199730376022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0505799780310374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6816200883629007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07016080947187639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7875233880627945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7147012513448392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7414642344197084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3695677746384362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9474920536627163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19921072281798569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.998042628649638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.30520117073425806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15937846803753652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9808995492799615, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6684461742100586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9680789464790309, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7124126572366718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217574041008282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6170233290772738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3315783715033382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9790153286009127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3033723893460934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8438223240413332, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5552727689333042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7414642344197084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.689469847120737, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.064801360291607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4530683083935145, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1346095394415845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3044503160737797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06909475888690819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4541928419395975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.947427670505117, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2647105976525643, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4843951463836906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22813488342674423, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2489682859107953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.332645961847378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.805785602953454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0489306585846392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.350214302935764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.517379434715943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6597676471521037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08281086505458268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.034393058792038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1607453331881528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.5046825567800624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2514244738097298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9024527269676514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06648307005675624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5296350809752322, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06889522019776523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6414837586958666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.805785602953454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1607453331881528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8659845028899928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3357329175711317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11136022688888947, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6618096909314133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8414043236420448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2328332006536855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1950027543611448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.805785602953454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1607453331881528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.025697665452060203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2035672715874792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8884664699099241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.319840499251889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.433604972859445, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.921646300887395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7467807792647914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.957206461932011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6561147493814594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0101837227731254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9674549748698176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7384292077199635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7899806848090178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6233940152452861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6770507384801356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.805785602953454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.270410878655316, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.060605806058217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.702056748322689, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9275877552114119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34015046941882643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.026299029878624203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7835735299758286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1172870790487432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.407909573379659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1569980559366202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9278484525973125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.305519100402274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6111542958510698, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.433604972859445, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.666626170688198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.844671593629872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1785017078966864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3914041827273909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06343688952763274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6417243766082382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4558004156458504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1607453331881528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10692194532691301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7463139106354997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6056798615508951, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5391658162521846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.147152565954707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1269692342506141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.767529797881047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0938287185778361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0846019286957964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4587700491620286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1367482372629523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.278922230589027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3072009121974002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3303246579624168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8001546283361145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8279024511524686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2630251742166245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3971326289917513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16802076571875024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.805785602953454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9115940820499097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2460126085019247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.872993664900006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1750556318393373, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2756307673050922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.433604972859445, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37456294026562165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1925194293013504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5100474336916214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4765002360182833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4599867738306767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.181743295022631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14373376188275522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.156182602194984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6839093400194054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7118274990396212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0141709755211448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.317628219109861, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2467961013258217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1556182804568687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.411108834279351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8518779022260958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3547292730214338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5187442599924732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1828814312264875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12277143177209499, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8851860930346568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.02366206786887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6344817085181362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2630402708551485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26080395088920794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5858740264672055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5484550736772034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7625334211814767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.974476034301399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24390604731126664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.313459276019217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.38703383585394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9116706731618067, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06264095061534047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4931388355462973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1802875569576767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9206772280988686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1967366465497251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3427811305934565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2412541909988235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4007012252670614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.587310698506579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.389922369513941, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7104420145602612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08214344222181169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6282853171072184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0679064682536776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15695151190897777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.437732294252571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1212891914012024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5937443994913076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0647784356925802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.647695839250793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1318835360997601, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2525406830409107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904254116976706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7614645619356177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0535299823344504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24904498511181136, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1076662687009047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3069716336102368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8705574598747137, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3962030526177385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5181585768987371, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3513326042972484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2527534650951886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2380498132971796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3615765899312868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3808959182566534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2294242106225313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7789630977997413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8014717443859671, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.469290946182774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0730039213232163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7364378114431898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9970754171652225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9982056278879758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.302757135115942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4976649849542989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2846815151924811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.524758337078449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2758573318782268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8678347755098204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5607300739818526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5986151360328293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3779161860813427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41627734558997653, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6696667056186172, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4180015855859422, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4976649849542989, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.090852550784671, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.84697026116109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9275501190460687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0911067611900382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08026572764813333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5138418503526394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10267935346141344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.815522521638575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9555091629639071, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21863683481107188, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36685289403011634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4000511369446025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11434811175928805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.344075589732858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7034378904694729, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5702496958097947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17384278460570224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11048584561013525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.739301036644538, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.802281997909104, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7149396108467071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8528787409026972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699656300163623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1349577930316164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8806512994225097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26846746335141713, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.06826152748268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7464631974770131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6258774911075109, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6943804937125501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3711066626429753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.073586969965386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1051893670836663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.857709564339597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9037622234438614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5897234128208693, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8084842331763238, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6462794290851268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4129989994492496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7363815704920555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.187931991073627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.693896774354639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1020878778772216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8876883617531156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9528580825244384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35876832028711697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7464631974770131, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8843544405888069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1217223962150768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8808502733829363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6215005188668232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7085395253754296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.293271836679605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7398725949090188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5335359485652575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9499525313295222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6128716745243729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5763777706729136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24686251752951432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.760848739130402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0412575316053025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3415003413441633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5196229473446716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04871704532225868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35922265206390047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8808502733829363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6215005188668232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4543819936303386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.017567632050719983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.383586664793499, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7058472508964665, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.912011862950352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5335359485652575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0871759622525865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0359871573472237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23015030371017675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.789775397531133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4042725776756786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.815554165950443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22612721478165304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.918660660259507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0880800117584146, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.852680567328738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35922265206390047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6215005188668232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.730078485679606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1111970243890192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8420803901053766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2646999162623188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6497062248618242, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9528580825244384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5335359485652575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.877927909245034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8023946145306575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37809280005494483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8843544405888069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35922265206390047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8808502733829363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6215005188668232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.256913995663167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9599691870419398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7085395253754296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1348240144319988, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.857709564339597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9513038770112558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5335359485652575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.155319044168289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618751321972892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6462794290851268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8914707980876049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.16277388638539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.730078485679606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.367994274034837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.693896774354639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.117418597742237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6241489206093263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15511732274401557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7257574692556596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9528580825244384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3875720155865796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1227746962007696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2343289529263493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8843544405888069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23805248109796473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15474903137481508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1747718642073828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7363815704920555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.693896774354639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.657017588993267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4144505595181829, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6650428699041822, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6907852075961245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.655339129340498, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20221307253234222, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0558265459551246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.935010502535449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6336487085957705, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058489913650542, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35922265206390047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8808502733829363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8898539054647645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.449034109129581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.825197617847119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9097776642209365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7085395253754296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6016358051879048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0370861330262158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.857709564339597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0998845381466712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6575529705852583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21650742059483197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9380129628445744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4209704378116945, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5436663456203243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8155269583490414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1803486115978488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30223792127225907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6990972336500925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6028808554308065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.527310855353429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9551995035615843, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9253437374926872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7212403175134168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6779008115825785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0337902236756644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0015631415409285143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0534155450867706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.200156283619837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0877857510371505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.194752186090425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6459083675119288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1515701112493643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5537124523027193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.903318173676698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7784429740793106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17289574691089105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.838142390635675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6473536236033318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9319895618097386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.86221256788688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07186565573769932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7808337440742907, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7105627240183185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.954459961836926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.199666608226876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.490866134082342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5436663456203243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3884424393781403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6044033143796013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1874635769460051, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7611992112216333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14941356883265303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07813897179463569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4801862169272517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.676426420173879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11249251653857795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19442601881349314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1515701112493643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19164337107176388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07324284326921826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16620169233813264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9230741854244494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.068333509013015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2789064729340254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19415585741298425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.014332495949919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7170860336927444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05426380086651661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9319895618097386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2811041427287021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.741868023058368, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.624417997146933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41023468617655406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.509734157359252, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5436663456203243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4193494970195538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5475434013687188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6805232411151378, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20331228483618558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8520788985046748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7271087002908607, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3014885597314634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9447051872248035, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3884001307814189, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.878631125514667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0670093155482843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1547583517249963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8155269583490414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.050684408512508494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13402089425477748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5437941192050282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1561180650834748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0564314714300616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3472449971063567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2662940211914613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03697660966422908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01738642774379623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1881067758754255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49669393646639487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.103703977171549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1846416958762349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2676657985487834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5540176741147618, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.261418489115294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9500314129765615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6679006754183838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.407424143159913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3766464005522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1515701112493643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4202580891463058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9319895618097386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2784490168514178, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1710023160102454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6994656873201568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5522774318911494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.741868023058368, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1779726682911282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3148111329993583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5282943060429524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1345132266526805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2789064729340254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9633266792830224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9496476960060429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1515701112493643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11432308630993714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9319895618097386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.062257859637662616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6063237581604053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8408284450759189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.741868023058368, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2672511658789287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6195464407195788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1299805778226872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0291053757125626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07879659985236442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17417355308385063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1213642907913495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7620177375110446, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.725524190777221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.14385286832735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9099056191453765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20458104546703137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0575237928976517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38783885523220896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5885628653051667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.007571401137309863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4774959472320215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6687246828887687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.917409441809097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12723785532459764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9438862715966228, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23840483334091922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6387647053443906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3491480294352052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7560156183015938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3612024250634791, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.397809650667348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.341528498006977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4378458854878913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.809593940668345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8063622009797834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.957632639912952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9259443649235427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7180796096098789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02901654495032141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.007571401137309863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1415427315690065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7314034805398077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7180796096098789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6382656228896273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6823294098940735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6122261780356846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3244729245185107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9849155416764555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3761161236771148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6536036389201918, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15941810484625357, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4614109116765173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13827232394968728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5832462518418664, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8205110042382167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.94891930021773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9006410093692575, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.007571401137309863, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.957632639912952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15885672137569973, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3399821754077303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7180796096098789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12079338246751714, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44006960015881313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9378533536641798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14627357759450488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17417355308385063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.433530133944869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9378533536641798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22909680631194998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.210010577248169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17417355308385063, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9143023733308546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9126148637296698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586113164117986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6931929648199193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1356358768556203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3266985993191003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4353089027628696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5510469091390184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007958175911175897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357765952133756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3665638394155114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6430402874223256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8952211621418837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.447083734142025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7612839431122569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0691683476237612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.396841064181006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7708844890785483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.594774717656964, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.112641486259336, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1906855172047677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5278015647860619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45094059214957266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9043509886424637, enabled: true}
species:
  - id: 67
    best_fitness: 10
    last_improved: 86
    created: 59
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911]
    representative:
      id: 9803
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1950299754701394, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2714585915029024, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.597305174189058, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.640752562160507, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9290991751590292, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4715126373889636, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.18074516951997538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6286268397835364, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.794918145734971, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.48997035248155, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6446564031738595, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.37138869797612684, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.46722137035843214, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3777367020680549, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4022286399712375, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8475395592024193, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.2719118237047917, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8125586405709793, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5820408816867242, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.242564482305642, enabled: true}
  - id: 86
    best_fitness: 10
    last_improved: 86
    created: 73
    members: [9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920]
    representative:
      id: 9827
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.035475874423274156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.05503231225150177, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7685941250280339, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1796108897606459, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.3248732145679165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5623215457903321, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.3416161286220305, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3224919768402335, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.357188599552235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.034622613254595, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0090083768771279, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.48694315644062713, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9255490951728831, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6598944521949424, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6193303336602413, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.525727877855276, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.1646378457138495, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2988678490107131, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7125205495681844, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1806987563835274, enabled: true}
  - id: 101
    best_fitness: 10
    last_improved: 84
    created: 82
    members: [9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930]
    representative:
      id: 9832
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.5637462442104795, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.12691385597819282, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6684461742100586, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.2606138621866094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.7015411966475726, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0248925593600628, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6217574041008282, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2011480621810171, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7859501528731767, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -4.1716091385494485, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2837674396436984, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34250508173576333, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.379714499822377, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3023493808920139, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1608800512196724, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4026000743054964, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.15937846803753652, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.824621419091171, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.5701653803869973, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3554043013618102, enabled: true}
  - id: 103
    best_fitness: 10
    last_improved: 87
    created: 86
    members: [9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945]
    representative:
      id: 9841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0728323635961647, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.0012945668955741674, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9205368606452936, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4723841205933823, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2622371332198301, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.325770900807189, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3082350612111324, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8018568533841077, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5695969477442085, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6883983183061175, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9443684726201655, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.674482982795082, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.492679755173257, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8349742354917983, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.137728857234177, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6160996307181121, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.308776431658066, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3432100453663671, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.4708115567548465, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.263169337990928, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 89
    created: 87
    members: [9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2622959033550893, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6850308750403523, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3644405582054921, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.2853360524521618, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1410564542160126, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.005799147588097, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6778129624652002, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.7004465503837802, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6679732330210102, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8843443812839327, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0187737597388804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.920636232583735, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4643458358249917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.48126727999159075, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.33483711074466427, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9599785997108365, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.9099475917753854, enabled: true}
  - id: 107
    best_fitness: 10
    last_improved: 93
    created: 89
    members: [9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.03834445992301, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.35922265206390047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6666192120365657, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5206818951020311, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.00866958727103, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.2083771505072907, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.618948365232846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5311448499611062, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7085395253754296, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9568975525510623, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5133721927942327, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8876883617531156, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.37207981168376, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.28798373325985976, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8330124023645844, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5299558234913342, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8142754658573685, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9021183824471344, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.8287928900991575, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5986811506820273, enabled: true}
  - id: 112
    best_fitness: 10
    last_improved: 92
    created: 91
    members: [9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986]
    representative:
      id: 9881
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0567112295296526, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.41442526668569984, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3866861693679142, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9059969433459025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5290802745402658, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.5787778698127344, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3443446315725578, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8141821183503235, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.07132652254001554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1515701112493643, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3263993429520123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.05876557639774416, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8708241360205725, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.653852860901671, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.25422336973265647, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23319753373554059, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.321186398198986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0600950626226795, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.8010527830748897, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 98
    created: 92
    members: [9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9890
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0555425775185054, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5580820649899434, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.079222126721288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2344908016454967, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0145268706102435, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8726626494807532, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.32029230411302745, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4301551256366856, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.084414062734, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9378533536641798, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4337303642026993, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.22699596413418113, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.38260057761770394, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0910696253947303, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4747881937585372, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.219477405047053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.17417355308385063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.39438702198447956, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.915102441968598, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.544579068630712, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 431
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2355505754361853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5365439441565147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.592859426695902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8800518872469746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2165397148782524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4967805230519917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.218712934008646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6978845763633381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022242985191711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7743278425158215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39051313874697335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49961496873653743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0438589156679907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7448830249910341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41886713811221865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33253592099003493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7194469894686114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3147761127722533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9663209413044969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7704940736641765, enabled: true}
history:
  - [0, 4.139190684030821, 0.06879965426193829, 0.43882132861431694, 0, 33, 3, 6, 20, 0]
  - [1, 9.504070672039015, 0.35384800258527815, 1.5129911095025723, 0, 102, 3, 6, 20, 0]
  - [2, 9.504070672039015, 0.5946728309401128, 1.683299718036752, 0, 200, 5, 6, 20, 0]
  - [3, 9.726555610494852, 1.08598499673747, 2.0401293660867443, 0, 381, 8, 6, 20, 0]
  - [4, 10, 1.6747247367309845, 2.393937416331109, 0, 431, 6, 6, 20, 0]
  - [5, 10, 1.7381018518715377, 2.4450740270057723, 0, 500, 7, 6, 20, 0]
  - [6, 10, 2.326655278652847, 2.550389992000865, 0, 600, 7, 6, 20, 0]
  - [7, 10, 2.6046149429463115, 3.079379179032091, 0, 709, 8, 6, 20, 0]
  - [8, 10, 2.9098442451893116, 3.22255165279305, 0, 800, 10, 6, 20, 0]
  - [9, 10, 2.5925505561237343, 3.1324709182684423, 0, 909, 8, 6, 20, 0]
  - [10, 10, 2.9056086110746464, 3.308259102931997, 0, 1000, 8, 6, 20, 0]
  - [11, 10, 3.132242143919254, 3.6560368139855393, 0, 1113, 8, 6, 20, 0]
  - [12, 10, 3.3007104647939376, 3.4205241309817045, 0, 1212, 9, 6, 20, 0]
  - [13, 10, 3.8490756095266727, 3.892242798787341, 0, 1309, 8, 6, 20, 0]
  - [14, 10, 3.222191478502001, 3.7893553741596344, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 3.4191298225597473, 3.5735661141284862, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.9584569159087564, 3.5995926693843545, 0, 1600, 8, 6, 20, 0]
  - [17, 10, 3.8419212014208517, 3.7726713843155304, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 3.525187884371265, 3.5364799170522394, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 2.956952187686352, 3.4524768722001857, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 3.2162677940156255, 3.447869452158195, 0, 2000, 8, 6, 20, 0]
  - [21, 10, 2.8504480186068673, 3.336666141477651, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 2.961693674848557, 3.499775544921541, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 2.5709763812371462, 3.2888055176660913, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 2.3102591056156374, 3.1153611775448242, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 2.5255453272577935, 2.9017419019438138, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 3.187539598674004, 3.379429548116132, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 3.3099660450542645, 3.5464967822268605, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 2.7714937472634262, 3.354546666897117, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 3.765748800139635, 3.924545682901844, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 3.954972374554855, 3.5907479683753105, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 3.7385675600108628, 3.8752486623177855, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 3.388446790799609, 3.7189997129867876, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 3.4005117230880355, 3.7106095553513843, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 3.6300236344655046, 3.516131527737612, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 3.1850310799044594, 3.142346402765051, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 3.112264142327486, 3.2264915504185687, 0, 3600, 8, 6, 20.01, 0.01]
  - [37, 10, 3.295602787648246, 3.545719082672515, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 3.633919274204888, 3.5428182418464145, 0, 3800, 9, 6, 20, 0]
  - [39, 10, 4.108087235106544, 3.7655699615585627, 0, 3900, 10, 6, 20, 0]
  - [40, 10, 3.1149305475651903, 3.45996815454775, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 3.4776082425093904, 3.6458371758036368, 0, 4100, 10, 6, 20, 0]
  - [42, 10, 3.493941189351476, 3.532845964942853, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.5196411116881894, 3.1008040080106687, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 3.5580992315258477, 3.695968574264545, 0, 4400, 9, 6, 20, 0]
  - [45, 10, 2.536358210275813, 3.2556451722299986, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 3.0463367327463335, 3.5135047788306775, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.9025835437312764, 3.3650952606099107, 0, 4700, 9, 6, 20, 0]
  - [48, 10, 3.6903805595579477, 3.5697276958058115, 0, 4800, 9, 6, 20, 0]
  - [49, 10, 3.4690638404634058, 3.602238842920067, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 2.8992600039533722, 3.534623802003335, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.937782450127847, 3.4427168285958194, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 3.0310549310332617, 3.335053729267647, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.0454260414375898, 3.43912661823437, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 2.8217543887756382, 3.445986046484722, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 3.0155926313577748, 3.2229535055177982, 0, 5529, 9, 6, 20, 0]
  - [56, 10, 3.4033467710322167, 3.58282034774091, 0, 5612, 9, 6, 20, 0]
  - [57, 10, 2.982994368824698, 3.416944130980631, 0, 5711, 7, 6, 20, 0]
  - [58, 10, 2.830205730741011, 3.460289358305044, 0, 5816, 8, 6, 20, 0]
  - [59, 10, 3.399198645116185, 3.296151502046644, 0, 5914, 12, 6, 20, 0]
  - [60, 10, 3.3357736868724497, 3.5306515161962335, 0, 6002, 11, 6, 20, 0]
  - [61, 10, 3.6194960786897483, 3.8114547194773443, 0, 6100, 11, 6, 20, 0]
  - [62, 10, 3.014108590264348, 3.353424007057047, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 3.0751754779370013, 3.2834012473410437, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 3.9923434473476647, 3.6530619046668433, 0, 6400, 10, 6, 20, 0]
  - [65, 10, 3.019486178994665, 3.4154786939414463, 0, 6512, 11, 6, 20, 0]
  - [66, 10, 2.8504718189727414, 3.2101632333227466, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.720919486864064, 3.1112363886103926, 0, 6700, 11, 6, 20, 0]
  - [68, 10, 3.3072769850725114, 3.568213461454857, 0, 6810, 10, 6, 20, 0]
  - [69, 10, 3.7836170971174967, 3.6996106673612084, 0, 6909, 10, 6, 20.01, 0.01]
  - [70, 10, 4.172107247611547, 3.8046091426372475, 0, 7006, 9, 6, 20, 0]
  - [71, 10, 4.203973470809972, 3.8626786206640795, 0, 7108, 11, 6, 20, 0]
  - [72, 10, 3.313168999883284, 3.5297171439458306, 0, 7216, 10, 6, 20, 0]
  - [73, 10, 4.007822418119154, 3.43818488186901, 0, 7310, 12, 6, 20, 0]
  - [74, 10, 3.541525205390205, 3.5492959741772987, 0, 7408, 15, 6, 20, 0]
  - [75, 10, 3.6770821003806566, 3.630632641178737, 0, 7510, 15, 6, 20, 0]
  - [76, 10, 4.358071535967543, 3.9410412949084743, 0, 7600, 13, 6, 20, 0]
  - [77, 10, 3.893141280570846, 3.724276186970442, 0, 7703, 11, 6, 20, 0]
  - [78, 10, 3.955621157880888, 3.765050883753662, 0, 7800, 11, 6, 20, 0]
  - [79, 10, 3.793207346334108, 3.808335184298541, 0, 7900, 12, 6, 20, 0]
  - [80, 10, 3.902247155844208, 3.723799888808164, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 3.502507305532256, 3.5668550871868803, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 3.8233071912000414, 3.79229558450491, 0, 8200, 12, 6, 20, 0]
  - [83, 10, 3.428274306904872, 3.554065835289515, 0, 8300, 12, 6, 20, 0]
  - [84, 10, 4.374918559363769, 4.10625048784031, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 4.327186640132476, 3.8547360455411597, 0, 8500, 10, 6, 20, 0]
  - [86, 10, 3.8789037551399264, 3.785212258104104, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 4.161295267620455, 3.804048351066687, 0, 8700, 11, 6, 20, 0]
  - [88, 10, 4.106657062521014, 3.8362374294200845, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 4.272245418818442, 3.9129372147227963, 0, 8900, 15, 6, 20, 0]
  - [90, 10, 3.255270094287539, 3.457096205583501, 0, 9007, 10, 6, 20, 0]
  - [91, 10, 3.6877116865825315, 3.7005666809100553, 0, 9100, 11, 6, 20, 0]
  - [92, 10, 3.9155124526846596, 3.6601144957493466, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 3.8625974339865246, 3.7275132222541623, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 4.67741486941729, 3.9700162207588745, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 4.226780087559819, 3.7951910483809352, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 3.568811301473234, 3.730905226975336, 0, 9600, 10, 6, 20, 0]
  - [97, 10, 4.507358829093982, 4.033566298194124, 0, 9700, 10, 6, 20, 0]
  - [98, 10, 4.391657515245924, 3.765116103412843, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 bb83a92c49231eeb
