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

rng: 3548523371155522994 8421064373914705396 12949167513918944062 6752200388017128153 12942308947579193169 14542544361824069460 9761016462569471335 16298638002816146314 12566401843432908085 8952714492638317680 13902973616472723384 1165060254972642931 5920170350497143219 4567093296900689247 15312757407835435950 17961703092355734480 18213111919312009196 16715630182091971146 18102268363225064493 2440103288000678107 11773865557110874751 9536112176028798411 14106424817920623351 6453901448908545660 7462280318756732808 4768693540871940896 10018886020263678152 2455916267340063278 2436341679734003769 18234690227774928676 7020655759363393271 11304309922326861375 530063754699506718 12509022214493477978 17879204973060845874 9978314797335810591 12166503449782375245 10619464368957390949 16638906466090554800 4657829703130689689 15014586674002349972 8306832193792828550 5012302595291033792 13629021183064854324 4876243093057757489 7186928410042552120 8672387629848943618 8007980044801386925 5191624840985679621 16454677341228627886 17909676773714090047 18153154513240769167 14126637173272425116 784212346424357328 13942252944016183518 11601155539094079838 15572499553928911054 7180928384014736278 7707128044920349849 14614283051598083488 14505981398054247470 14970865118558430779 16786960922790197085 11703230287863826132 10104802244361902100 2514138750619728399 9977934971866245496 16989601147669310119 11031084601309584473 17466531209796845192 4327195544004820770 348707485126170130 144878531382019880 7574806686571697415 7250954351867586182 17642942474720987330 17110853785758965537 8474553219401883789 14775967051103794411 8003566917443019855 14276309679551679566 643848226629536592 11286570667162775390 6863800241568587467 7276981638426784745 14563703111158396145 8263511377422305295 5606327325970522371 8262135218054521430 5433136085259339157 11280896205942578539 789548336373672397 10755072604969306062 18323061681994015502 6984766115086411383 9749302643747368603 4349702518258381468 7513934362326533611 11538046583307915722 16683608349696541058 13920531944478266803 15501532989625753458 8401363588109398441 2854894453829835817 13160781562663080337 12484586858239608997 10863890268535431705 16481963567431791996 932730025626386481 10461177912993685804 291738375513057709 8549043663704831396 14466396649637297932 17258777408669622945 3737872524118315543 12688649171194239073 14098152194263729458 16104963419853777900 4282223457016184462 15533712782052892224 12583557282509149269 11469184113636086002 14051252383440076423 13834502279732794528 2128976762707922444 10646922924748026 5839802701916211744 16820113423157599329 11415883307194011066 4393057581406855386 4547510126005860234 1716721755875294518 11991958600759623456 3162153309080268217 2632916306799262297 5987164696182785738 16945461848768865577 4337277664026623264 1952502994545495072 6283346707758410749 13213415805492141213 5446271630761670884 12652833375904257745 18263935737361537181 14549572492552516070 15962882475647351136 7886505057059783205 4241877268790786526 9738668314864983198 7118521990337379389 14730132601077185047 3356133959363818783 9374737775300128866 5779249214953866519 8533309844482440436 263126550651159559 9498578705840941314 13392968778177052988 10496475621375734577 16399662486834060040 1717079001287212509 16668137331779511259 10023863216287050037 11112429359512328872 2464973838262609776 14574112232614331605 7939031211876841570 8297269480354949781 2107022729009584551 10173414997343641789 12553006306369157612 9417854915677783372 8430304554633019277 14611831684098044356 443355866950091744 1783607020322366828 6868058318682972801 8004444930597432922 5791486951577456251 1479620015222653617 3808732972324458047 17538340888575239774 13917402174402936491 15130183976207992529 4552344231385278290 16620312866042111709 6265216579403721863 1410028484381034918 2687075149436519212 17971865129110745241 11178260040822054285 14612084044150572410 6118911084286562470 4322287157405599427 6388901147525560908 4009713833269474679 10404740448234611564 12306786946445038675 6412406551971345994 16772899187200850462 16103361065549067684 3214895894103131826 7266857523289529360 984069937406735059 8851679154109789604 16395246726482378216 302111686544711715 3622520245459327534 10153399226578787286 1478530119301531926 7478340101145364532 9164717240980878943 2489058920282004652 14790854683096949596 5106427698996065092 16669396991022840903 1574458868712543567 15318997612627512928 9772834528894298289 4374455468555319776 1508392842502353471 1866170042556378402 3320711111402710665 2139379158172175380 1016283564015473145 13604464041836450122 1133239998770134851 4738866874540864556 16389870353556533553 7776985678047307961 6883111705558774972 9565575858934235679 8021164326159560111 3129891482615672151 9523037771938727647 8331252800952859610 10511732139867254576 11787269374551051050 17475976598461131042 15951254973014113586 16772699957268767665 17384808353028143061 11553256527295472515 2365176097490517477 495768866938164604 5967653599024728830 17848259666883653345 1801796177130307821 12707875570528014726 2971240752075704585 2875537912279973907 14866998112719229343 9729204498362734599 15585761497131581361 10599954054129149437 5506562014805566781 17336752381703599978 4207797789551749793 17191269782676199894 3151244648897704492 2146597502280473168 40785442805615439 11781929826841744125 4588062576374134973 15248383123663246293 18151718143324460577 3781549584054517141 1110687795315191470 17353749371300936811 11237149498086887983 15409493591547501357 2096003677001869220 14770055339942306296 9112317554150389386 9155155652840340733 17400826152688172714 11368640599946497147 3469092196757729008 1819293447337146124 17435133969319498984 18324899886805181098 10013275381733612193 5422674975423076700 11511897004171111424 1429949584449982807 14835829301890181889 1720975440660545487 14269645638951928818 8848973388412772078 6663573246013175475 3499808629662711346 5966346119497520457 409063105631302665 10618256600090737257 13961408910473802610 6138775151070116580 18004833936223366455 7618128442906613864 10874431943185172648 4239253758851341226 15473577720656548786 9942379481656104582 13518425593377591054 7258878923640286690 16793519512308089311 12178154542720690859 1947259526630629566 2054090159364595396 4520757178076721858 8444229040837342804 2933672696391831537 3260445217756251870 32
next_genome_id: 10000
next_species_id: 229
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27], [13, 5, 29]]
  splits: [[1, 5, 13], [1, 7, 11], [2, 8, 12], [3, 7, 9], [4, 7, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6877707882877926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2593922381688374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9453594780538792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25493801567595753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8156669436460673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.054849329045193, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3016987521824178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8369835540670539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10703434953456196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3861992342803059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9669411269606039, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4413755704038863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7150028327403957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39466801854384337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052360877213349255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33322231576250017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529062381411497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.466789220164343, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5157359343245668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7236411121568787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26605005102691676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1513745275543474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04095741030170569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8772727505271052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9257743016506346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0825107574961021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6524483640642811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1881742322774342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07579681947063814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5662043300979903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8275623887405268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.793360910235883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6017202681449132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.399341977944965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5882938779111978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1010409481052006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5489228214482785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4230023913001053, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48447176450199503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6948233188625603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0057112508487516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7427866043694829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4088266285018611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5121903307152684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1289373779102907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5178900111561567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14153541733192754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2633387974447473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.30400130317032953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5083816537523015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19318683692206332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563516286546597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3080509250601492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4640805358806855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010909702715161507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8425462531369112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5910674513817393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3905079462817391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9317182424388623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1028075624291092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799733926706073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.976306669492659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.301926655342798, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1613162307195077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4195759102546437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1691579608095057, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6586376498347124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16533340318818465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.128151802116754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5726117956226467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19241555166709728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7860816732596986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05242801675032782, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3080509250601492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28678356666619237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.00513320296611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5740749589695695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2124654685036296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10993801019262305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5426707655754139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3086396706948485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5563615071831287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.761663922952769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7200680051713567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26799075552435525, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32603186265356926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.597981136574109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.412745107890252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6178164546295004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3520053321531489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4066034049364813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42147438210286703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16104981328876478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1524391904806486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38864036285519243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4227847108959193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4061266605562813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.90768996187127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.45514788492597297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2426324749459397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8382935944104848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20706249519885783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.887916386051617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.54425956320485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.971271178281034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2551520590569862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6569265898799692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.992517802681264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9266085746543183, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07589323386133673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22146447786689435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0944629903795353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3071039575320698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1078435030235536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.349069003492702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8373857018267005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2819255234912355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0152462453255748, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1017549130888398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5324153563509368, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6421785200112793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4312541555016431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5290443967925436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8597265719583669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2781112666863013, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265915124464815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5457341833668761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02717371169663685, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8565612989583694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2483644190742943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2484649065673116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4493420047246643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17799928802246529, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12950201913367151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7890886206474352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3182365746544756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2453744632776216, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6540422173879665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40063861106135024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.908245296004551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4010562820800119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0669980925569379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2864045882557527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7190609357787995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9689045535671807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8803665951681063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04744644462223818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0492211300633687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5680002565650266, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4312541555016431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8153446332285548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.228335170822226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1425988728710474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.375612084834493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3851686317640635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9796760925832864, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26249257165231743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9839241400586454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0798475550867603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.985737312399711, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043923237321299935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8136336984083559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7699812664077348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.315155331866762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5823710663030357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6905700468708279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1903813957543727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8066045439082926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5799857734694203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.609548907640155, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10588837383809274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3249928169374888, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6395087957534282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2107068471343296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7435969561017468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24572532547759252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7499417502321113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8144487942124494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9626736015526097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6939517633224292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3863264185073585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18657792821550212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1222512314737556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6572518771598256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.049595444702647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2790549097133809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7345830356163305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1647859217741996, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4338691729302029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4010562820800119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8616964053443781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8803665951681063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1613693820582222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46424485538380644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1887007691206466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4637229448808973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.29715482677126, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24572532547759252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9076715177192267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8131366529174713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7808288135373196, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15954497804696022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3059354843291509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.314033973397098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8153446332285548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2959768979271298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1425988728710474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.375612084834493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.797892216743832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6479026478147245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1887240133015466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1373525130961508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.991012782205719, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6368242655179965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4526741282338345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9626736015526097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.90768996187127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.156895643781949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7357287333648961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1524391904806486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.579176344911625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44057825637551734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010909702715161507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8794923610849151, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8379752177035515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0059248133778869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.045036626682115694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7569975032956642, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7629129187007119, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7549788158238905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28428475805552245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.557928402432725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25952628286864987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9194921647344325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1026133299977026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3171585813755975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2449003320772778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3050785787267004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137130120969576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.480951196076714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24115251675532678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5172906941264214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9146673634198268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7207701858503204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0135647538212067, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2633387974447473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9317182424388623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8487290282745827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5775106761651783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0806413935386747, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6444504193325902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25714649253710814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18129836772486854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35765528726458007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6388729659229165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8136354108971112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.267977413774233, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23966387190866922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25066036378034895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.850142360490508, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10925434293792469, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3893018149406728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9602384354186502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6845594613694768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4434561053859514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6034841661280805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.415469187622959, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5401185447778887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2742064999345578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3160069093360373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7638329074305515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.557760916509972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7439128284850854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6735704691612527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7284885184155394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32856098908859627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.004444820744941, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9193420281621194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.030457389528838447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5640334172258255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2551520590569862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7338503256094406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4470061893427395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09960855299740667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6763446914104965, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.297960219393173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.072596611510215, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3171546706428297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3397970991186026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9756916323190595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3126063942043881, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43896510354459967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23316375468028439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19318683692206332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6156543876864027, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9193420281621194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5901644546083658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757772758169222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.766225547483204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7939803368071485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5910674513817393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8977660309287091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1319127848143546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9317182424388623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1099946881111538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4470061893427395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09960855299740667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.355082043656025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05128891465093188, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.671723927499435, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.713572364941604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27651083935566884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8974379944926237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2350192903663528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7407930300320613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13871207398499147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.995803712507739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4470061893427395, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3824782531515688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.054416971895308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.297960219393173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44852083964557776, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1804349135369996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4312541555016431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7142251038206742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.817393532716249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07309348132270088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6993398417942288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5815776832942163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8370648636669585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07388259789418306, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0534403206902834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37683692679422465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9059513098585237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7573541518675991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4389949341146904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42948606167111913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0568679864186055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5910674513817393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8414911710303591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3627504733297828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6864850630613832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2308942822929971, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6613122981635529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47929440703077186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8958848915468143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2523520477344725, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1839880387298785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9883515816312731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2484649065673116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9728814281674903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7285668440966806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03170283494486092, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49982183745953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010079064033608254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4227526298923987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5437034051158245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2610952493978156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.555802847443495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4640805358806855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6578839518771062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9384533592505016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1336734415050675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2817304778933531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.377072878499922, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9317182424388623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8155309939085624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.485060214872694, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8577506928028603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009686424119371845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951969525005851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5290443967925436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.301743408908516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.577270756535186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8429393315587368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8952122512598084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.543296587225266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3957274534073082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0856279820512171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.315155331866762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6141442480462804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24240105936452308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5185908411943949, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6078873015883755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1700923850774096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.086151741301151, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7345830356163305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.908245296004551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27651083935566884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9479551187196333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42900106351944317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8616964053443781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1998888741836646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.186903967347348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5911647440294628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6713380735309367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3824782531515688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9942962444633165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18846169026416626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40105136594925506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8467123651669999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06184715966651699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3071039575320698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09636475149031756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09657478126424524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23911655391612263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6569265898799692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4376225535608016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1019097865447942, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7869732694164318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7427661876583023, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3584854636404726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6444504193325902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.029781964434675012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06184715966651699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.015745994350036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6388729659229165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5292843150049732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5174719595954331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5327768118845181, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2619246426610893, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0580857724091723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2731660161756184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5284218714811707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1998888741836646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.486304828388702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28059974110793284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027555854755809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5802571832753912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9611164988746878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0549240588035995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3824782531515688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18446757186709434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4662196162721384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9193420281621194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24415815303327912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28678356666619237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8149805504369287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.013118058602279714, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8292437018418892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09960855299740667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6414399254949608, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.630133540264626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.43380255433931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4338691729302029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4010562820800119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10265562230968706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951969525005851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5733260956065434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6993398417942288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023416968337114458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0541241039797349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8370648636669585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7892156153158965, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029895369828188523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7910484050684582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7439128284850854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0339161126069785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.026895845533564833, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7284885184155394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32856098908859627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9084521782466477, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6907888037744214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5807913702945096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8853563493499531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.218414462358874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28678356666619237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18820007905614222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9026721624093813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7063052010745579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0549240588035995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09960855299740667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23784323436469568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3486729596907385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2213439473979334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7320124187021957, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2843540043575691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5771089250714896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6017202681449132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9756916323190595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19724355356819206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.802788467127733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.222854101320023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12230770985517836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1498032890519294, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40167240577023045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.454851864606368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.513166352163968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8729754902465348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5122169622386714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3567671421090317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4958389863289572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29790730943852306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7284885184155394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3765115679897209, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.868686105840821, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0860784114786917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.908245296004551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4338691729302029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028895184812282038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3079116231628331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8616964053443781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.282666032741501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1613693820582222, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1984138300933418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1887007691206466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6191572453450577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2920989964882788, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7345830356163305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9264372829600462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5564187120064439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4338691729302029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07786300792271317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5739277249887402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5122169622386714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8803665951681063, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3574240218733986, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.008283487138137424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3814640291345999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1887007691206466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32856098908859627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5680002565650266, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7844311620173927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7573541518675991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4640805358806855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010909702715161507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.308054117726009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6017202681449132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9756916323190595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2633387974447473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9317182424388623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3502555598712167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3202104891553956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5159138853971673, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27309712414006015, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0435393465961393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38994185146111265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0196998415013998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1769144407569796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.25049528239947705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.568047504215398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30859456577290656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05015299865167866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.724518790590474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.297960219393173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26209187314092564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44137515252525017, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1587714655721557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951969525005851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8138787243491918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1305948000543364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0122714642305404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7083783277809472, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02717371169663685, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40167240577023045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0516284212494964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5122169622386714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3567671421090317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4918133277436591, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7284885184155394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32856098908859627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.004444820744941, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33036913511425003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1524391904806486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3407185131543947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.845381164550828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3834012973760299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.198457052103627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4484201933150855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02280782746067822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8107783367776029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20101170969873977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.060850624024702, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4351137743632043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9083989119053659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2429727015511018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6420610999269959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5712151849449273, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7832342648456876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 9963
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4864272853281948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08960652566054611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6120976378014026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3787598343232952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10165457701759884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4236454884276297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6067229138682354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2742064999345578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34463185114859063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9887950153942213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7939803368071485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5910674513817393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7439128284850854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799733926706073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21810064780815142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.911241722902659, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6011783413614968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.315155331866762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.55115471933413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01414867537982159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6857817985445908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5153267832444377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.759439888694372, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265915124464815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13095048659959008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.892950605208704, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8331020107280154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7663228645562307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6027812113053252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2829208227974821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5915520119807165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.054367398173768455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9078438240843151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2196634301051774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9262033788137092, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18330616300987423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.863875645523985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.028718850386765915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.173076086521144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.459474988605821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3071039575320698, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8583126267150336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0122714642305404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.577270756535186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8429393315587368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43471121695008674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9183264203138553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3482703363733357, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.713572364941604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5700496016234087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1192304694190596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36412458349569143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03057854443913746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6184242310262601, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8853563493499531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6998143207542251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.074008614429025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18820007905614222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9728121343114513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027555854755809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5802571832753912, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9078438240843151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0549240588035995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8682243316044755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18446757186709434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.259236454945873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9262033788137092, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.528128535917997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.761935395778321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2742064999345578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5469220938827245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.557760916509972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01414867537982159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8265915124464815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1839301465485894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9379639072784656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.96225837067887, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5361452860654965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8950535208398449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1377901729521268, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40167240577023045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5580176295868966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6364544054554426, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3567671421090317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6428886757848584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6560344661253414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.017703315946283937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5650346563678734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.004444820744941, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.713572364941604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27651083935566884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8746737187970665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.682465954494412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0928287474279361, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1362194471273632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2060953972338398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7173852610664806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.876150570041662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21825600455678584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03057854443913746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6367968785751615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1904483414397074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08544371880924796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2818443114916649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6302628998263866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5910981873626564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7961033654414345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1839880387298785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8400599908629212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.537028604583368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6019849888232682, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21053539353601503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32359681716519584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11007441822232228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.787542274455531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6124252178314508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4310885702080873, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24889436204753967, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24572532547759252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.029081520576381248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9625549716331678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9626736015526097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.90768996187127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6713380735309367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3824782531515688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2891329451148804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6102875115851466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8389474888383398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0660059834743039, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1998888741836646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6303335637053226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13871207398499147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4937666899453452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5754708431685448, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7330344007838363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33563507425468775, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4324171572191233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13248173015707865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6444504193325902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.104838118856056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18076016511548765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8148293139487341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20436908651973884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579745250455817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22088883058837913, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6388729659229165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7269057677805494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.017044661703355724, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.50395953727487, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2742064999345578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7638329074305515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07885509257243806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7456669409677287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0100623954261643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33302097978064177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1197161814982255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0129084625236369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.45933523436452534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2666155825984259, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8853563493499531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.660608221459801, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6998143207542251, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6027812113053252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5268882984489296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39310436938507853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.486304828388702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9027555854755809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3995190324750016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1679297979873102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0549240588035995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2196634301051774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18446757186709434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7381137385563759, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9262033788137092, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6795912729306234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8235696817893565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8153446332285548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2699924349671248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6017202681449132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.375612084834493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21822703190338427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6993398417942288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09582162705751762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19318683692206332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.985737312399711, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3584854636404726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10403224066020567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06184715966651699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.910545789316247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5521649029887756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6991651297304589, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4908632717219246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4504159315714752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8572434593994801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2704372870822416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31229377395161184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1672107763736792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8768821202807044, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42685007175951883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4932308259580725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9090108062555547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4120613483372451, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1546930577598182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4816531277498353, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6439487724913412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0983823846635046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04531951620150193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475824605483454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5250921512895443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2620689912845492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7674629593028272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7714784448123484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.104397479872621, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9905313396826869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.908245296004551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4155247496986443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4010562820800119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15483691453651927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4383876596080537, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7609334977392345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4967478770312286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3928137152914042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.944270012854235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4393622795474321, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.929034781391234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7551315820957287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7488979397843707, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3584854636404726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009686424119371845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6851000187495913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5290443967925436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1305948000543364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7041810757813355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43471121695008674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38175604362384075, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02717371169663685, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.623299566483589, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02411951191168557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6866248321909241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2779199694307085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11670007681434091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2453552707407096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2551520590569862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9200726291537282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8387321227899068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8132540388345104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.392318979881147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3204837062219317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34144204447860194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7044383104166858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01414867537982159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37123922635090456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0618222689189758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.696147849940059, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.324015743247553, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22986158087496142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1757772758169222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.357945230727658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5640334172258255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.557760916509972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1233004211591133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7439128284850854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.013118058602279714, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6383155030521881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22070460246238124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0914981835351023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1681057069280107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1524391904806486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.362027262094969, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8979106043679279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7361772854236615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.381408026585619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05157487560064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0536125623410406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0178207532750654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3608924397479163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36232086792040313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18605695424006963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1441283784863163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5647404007518804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9626736015526097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0222153588635683, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4694932178928487, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5398297900043652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17519540565617572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.024729179155629888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.713572364941604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3037961719206399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0486369739898225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19750270977694973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364419217968865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5866130462688468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18665861126529432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7173852610664806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6713380735309367, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.21320376482123948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4659978487371794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03057854443913746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009686424119371845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1524391904806486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4312541555016431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.844117238043107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3283863137989973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.271300798478287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9374769550312401, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.42050256713603296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43471121695008674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9183264203138553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18393719085109903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4446944893414928, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3792522834885335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5075977915197072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8920668853156193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5817958785154664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16870457492922464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028088403536544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26150677948365453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6409390906779342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4243295080890041, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5140222904905796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3905269521737811, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7343310783843042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2069850965123807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6802231032883324, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3584854636404726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6589166320468496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3623440483392684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5122169622386714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.062810291511444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26188076065799004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3256278777235715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.357979387829439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8420478536936993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32856098908859627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.004444820744941, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26209187314092564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009686424119371845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.586592077006191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7404516517108217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7570581218779117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7951969525005851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5290443967925436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0122714642305404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43471121695008674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33302097978064177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8462615876388988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1333850825060972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2783090133469184, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.746887863189478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00022189121288254676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3080509250601492, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4640805358806855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.010909702715161507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7939803368071485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5313849220456732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.90768996187127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6512819111791806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238556777668687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9725982066913619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3702385163311017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5799733926706073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7599315362945317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5085173754517243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898407058065019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8000914638852723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.368977103733139, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5305975996716171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.009686424119371845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0113216609313542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.006235307385435096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9625549716331678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8344627367841673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2009072809726804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5290443967925436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1998888741836646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7370177124912571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13871207398499147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7173852610664806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43471121695008674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.322996334291773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.071800663419723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18186984182418617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9942962444633165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7234872353118529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02717371169663685, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9714362201226483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6444504193325902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.641713048982705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36968848126876186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06184715966651699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.436905265506507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3317166229385218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007085541117660854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2619228936426994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6290027018569577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14503160383314553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6419989345243999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6664761696057703, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44909920150041477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3655235555785761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9201307900935616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9048767551475909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03780830500457072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2484649065673116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7638329074305515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.257766393602437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074387068135282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1158146064693959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3267575969021137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2276148686462078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5933148819315113, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33302097978064177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8846989895970623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4518278603171279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14973375593045557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.00353936443461, enabled: true}
species:
  - id: 18
    best_fitness: 0.6619373337462808
    last_improved: 9
    created: 7
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9907, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9919, 9924, 9926, 9928, 9929, 9930, 9932, 9933, 9935, 9936, 9937, 9938, 9943, 9946, 9947, 9949, 9950, 9951, 9952, 9954, 9955, 9958, 9959, 9960, 9961, 9962, 9967, 9968, 9971, 9974, 9976, 9977, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9994, 9996, 9998, 9999]
    representative:
      id: 9826
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3584854636404726, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.49493575495174624, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4902113668180959, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4734187665320477, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2229911493877945, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.40167240577023045, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6196203096888656, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.5551942371150687, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6712645838255848, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5212728678172944, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.5637529476324439, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.19153779173438565, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.455149749320967, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1668891909852008, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4701546441197636, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7429737855767267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.06402178313824758, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 210
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9918, 9921, 9922, 9925, 9934, 9939, 9956, 9980, 9992, 9995, 9997]
    representative:
      id: 9885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3708125000057643, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2240450857033447, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.766829327880189, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5422822706949711, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.187639650929856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0127172616160591, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5485152584833548, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0248759394121942, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4213727207227953, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5068778967298218, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9183264203138553, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.181580578313953, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.46763376945370067, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9070607063879152, enabled: true}
  - id: 213
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9927, 9944, 9978]
    representative:
      id: 9818
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2695168139104924, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.2240450857033447, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.766829327880189, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3114289315238858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8560438420683067, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7951969525005851, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2350192903663528, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0248759394121942, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.28294049026357915, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3548333251565958, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2055538838314992, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9183264203138553, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4980731169066943, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20880644380764007, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 214
    best_fitness: 0
    last_improved: 96
    created: 96
    members: [9920]
    representative:
      id: 9840
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7345830356163305, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.44580466037079425, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9470509300671273, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.20706249519885783, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6998143207542251, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.27579021407695004, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9636307777511375, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.585490639597164, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.174276547969557, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2988170206324105, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.0518366349307207, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9027555854755809, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9459593730330333, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6500063812891542, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.65140649966536, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5119720092972107, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7076903443246276, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7668348394192018, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.872116238226762, enabled: true}
  - id: 217
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [9923, 9941, 9963, 9964, 9993]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9931478102357865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4479501545847557, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1839880387298785, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.0621824118862806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.651607992138372, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.29871642093447404, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.620623634584364, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8345189610030367, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5992021954134382, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3765922487502181, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.006498002936914785, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.18872627127405214, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5450156024230814, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.44951243877123215, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6693135538242979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.29688944095206665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.015521817755024703, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 220
    best_fitness: 0
    last_improved: 97
    created: 97
    members: [9908, 9966]
    representative:
      id: 9825
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.2228056489808301, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.728821958777154, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.023029498039853324, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6434290491397275, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.010909702715161507, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2350192903663528, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.003771967153104905, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0853827700420067, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3888552661147085, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09474555127984896, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.995803712507739, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4168188828964907, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.645554742984206, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7429737855767267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.297960219393173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.1619022781151601, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.696699062051368, enabled: true}
  - id: 223
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9970]
    representative:
      id: 9844
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0152257318783553, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.18570840371631642, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3527891416876925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1757772758169222, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9375340209114096, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.08973931926113976, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.22004125613012793, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2350192903663528, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.26522401057374, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.46403970866321975, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4788286733002456, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0388744360589188, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9931804421393918, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.995803712507739, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7455859319570557, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.100264206995281, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7429737855767267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.297960219393173, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.32518470637499974, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 225
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9906, 9909, 9931, 9942, 9948, 9953, 9957, 9969, 9972, 9973, 9975, 9979]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.793360910235883, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.35121425417824437, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.017956389690997, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5373180115862306, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2139791416878352, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6017202681449132, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.399341977944965, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5882938779111978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.1682290340385528, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1010409481052006, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5489228214482785, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5060929377252255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4230023913001053, enabled: true}
  - id: 226
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9940, 9991]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.37683692679422465, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9059513098585237, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7573541518675991, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4389949341146904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.42948606167111913, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0568679864186055, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.132673543735154, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5910674513817393, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4061088471250769, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8414911710303591, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3627504733297828, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7309981231501802, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6864850630613832, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2308942822929971, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6613122981635529, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.47929440703077186, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8958848915468143, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4633533530584244, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 227
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9945]
    representative:
      id: 9945
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7345830356163305, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6314316026343536, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.908245296004551, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27651083935566884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9479551187196333, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.42900106351944317, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8616964053443781, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3670274949836108, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1998888741836646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9303230472394551, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.186903967347348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6833572526495939, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5911647440294628, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6713380735309367, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9422144127366638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3824782531515688, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.750603762502377, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9942962444633165, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
  - id: 228
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9965]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4794282869656053, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3563802132876463, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.21810064780815142, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.911241722902659, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6011783413614968, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.003916649892994006, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.315155331866762, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.55115471933413, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.01414867537982159, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2588538742031447, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6857817985445908, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5153267832444377, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.14520297049677744, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.759439888694372, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8265915124464815, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7590694659424106, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.543207856018483, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.13095048659959008, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.892950605208704, enabled: true}
champion:
  fitness: 0.6619373337462808
  generation: 9
  genome:
    id: 959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
history:
  - [0, 4.918118289159479e-13, 4.918118289159479e-15, 4.8934659119179944e-14, 0, 46, 4, 6, 20, 0]
  - [1, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 100, 5, 6, 20, 0]
  - [2, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 200, 5, 6, 20, 0]
  - [3, 4.918118289159479e-13, 4.918118289159479e-15, 4.8934659119179963e-14, 0, 340, 7, 6, 20, 0]
  - [4, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 400, 9, 6, 20, 0]
  - [5, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 500, 9, 6, 20, 0]
  - [6, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 600, 12, 6, 20, 0]
  - [7, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918002e-14, 0, 709, 14, 6, 20, 0]
  - [8, 4.918118289159479e-13, 4.918118289159479e-15, 4.893465911918004e-14, 0, 800, 15, 6, 20, 0]
  - [9, 0.6619373337462808, 0.006619373337467727, 0.06586193312293963, 0, 959, 14, 6, 20, 0]
  - [10, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1000, 1, 6, 20, 0]
  - [11, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1100, 1, 6, 20, 0]
  - [12, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1200, 1, 6, 20, 0]
  - [13, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1300, 4, 6, 20, 0]
  - [14, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1400, 2, 6, 20, 0]
  - [15, 0.6619373337462808, 0.006619396698589052, 0.0658619307754686, 0, 1500, 3, 6, 20, 0]
  - [16, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1600, 5, 6, 20, 0]
  - [17, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1700, 6, 6, 20, 0]
  - [18, 0.6619373337462808, 0.006619582418425923, 0.0658619121423641, 0, 1800, 7, 6, 20.01, 0.01]
  - [19, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 1900, 7, 6, 20.04, 0.07]
  - [20, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2000, 3, 6, 20, 0]
  - [21, 0.6619373337462808, 0.010377405798714106, 0.07540690011492314, 0, 2100, 5, 6, 20, 0]
  - [22, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2200, 7, 6, 20, 0]
  - [23, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2300, 8, 6, 20, 0]
  - [24, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2400, 5, 6, 20, 0]
  - [25, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2500, 7, 6, 20, 0]
  - [26, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2600, 4, 6, 20, 0]
  - [27, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2700, 11, 6, 20.01, 0.01]
  - [28, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2800, 2, 6, 20.01, 0.01]
  - [29, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 2900, 4, 6, 20, 0]
  - [30, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3000, 2, 6, 20, 0]
  - [31, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3100, 6, 6, 20, 0]
  - [32, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3200, 8, 6, 20, 0]
  - [33, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3300, 5, 6, 20, 0]
  - [34, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3400, 10, 6, 20, 0]
  - [35, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3500, 12, 6, 20, 0]
  - [36, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3600, 5, 6, 20, 0]
  - [37, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3700, 10, 6, 20, 0]
  - [38, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3800, 4, 6, 20, 0]
  - [39, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 3900, 6, 6, 20, 0]
  - [40, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4000, 5, 6, 20, 0]
  - [41, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4100, 5, 6, 20, 0]
  - [42, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4200, 8, 6, 20, 0]
  - [43, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4300, 7, 6, 20, 0]
  - [44, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4400, 6, 6, 20, 0]
  - [45, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4500, 6, 6, 20, 0]
  - [46, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4600, 7, 6, 20, 0]
  - [47, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4700, 5, 6, 20, 0]
  - [48, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 4800, 4, 6, 20, 0]
  - [49, 0.6619373337462808, 0.006619373337462965, 0.06586193312294017, 0, 4900, 9, 6, 20, 0]
  - [50, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5000, 6, 6, 20, 0]
  - [51, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5100, 2, 6, 20, 0]
  - [52, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5200, 3, 6, 20, 0]
  - [53, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5300, 6, 6, 20, 0]
  - [54, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5400, 8, 6, 20, 0]
  - [55, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5500, 10, 6, 20, 0]
  - [56, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5600, 5, 6, 20, 0]
  - [57, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5700, 7, 6, 20, 0]
  - [58, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5800, 10, 6, 20, 0]
  - [59, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 5900, 4, 6, 20, 0]
  - [60, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6000, 6, 6, 20.01, 0.01]
  - [61, 0.6619373337462808, 0.013238746674925616, 0.09267122672447937, 0, 6100, 10, 6, 20.02, 0.04]
  - [62, 0.6619373337462808, 0.013243748420735755, 0.0926705255496971, 0, 6200, 2, 6, 20, 0]
  - [63, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6300, 3, 6, 20, 0]
  - [64, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6400, 2, 6, 20, 0]
  - [65, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6500, 2, 6, 20, 0]
  - [66, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6600, 6, 6, 20, 0]
  - [67, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6700, 7, 6, 20, 0]
  - [68, 0.6619373337462808, 0.006619373337468459, 0.06586193312293949, 0, 6800, 6, 6, 20, 0]
  - [69, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 6900, 8, 6, 20, 0]
  - [70, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7000, 2, 6, 20, 0]
  - [71, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7100, 7, 6, 20, 0]
  - [72, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7200, 7, 6, 20, 0]
  - [73, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7300, 9, 6, 20, 0]
  - [74, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7400, 4, 6, 20.01, 0.01]
  - [75, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7500, 8, 6, 20, 0]
  - [76, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7600, 5, 6, 20, 0]
  - [77, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7700, 5, 6, 20, 0]
  - [78, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7800, 6, 6, 20, 0]
  - [79, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 7900, 8, 6, 20, 0]
  - [80, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8000, 7, 6, 20, 0]
  - [81, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8100, 5, 6, 20, 0]
  - [82, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8200, 7, 6, 20, 0]
  - [83, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8300, 2, 6, 20, 0]
  - [84, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8400, 6, 6, 20, 0]
  - [85, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8500, 1, 6, 20, 0]
  - [86, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8600, 5, 6, 20, 0]
  - [87, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8700, 8, 6, 20, 0]
  - [88, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8800, 8, 6, 20, 0]
  - [89, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 8900, 7, 6, 20, 0]
  - [90, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9000, 9, 6, 20, 0]
  - [91, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9100, 4, 6, 20, 0]
  - [92, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9200, 5, 6, 20, 0]
  - [93, 0.6619373337462808, 0.013272049754496888, 0.09266706146721046, 0, 9300, 8, 6, 20, 0]
  - [94, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9400, 1, 6, 20, 0]
  - [95, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9500, 1, 6, 20, 0]
  - [96, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9600, 8, 6, 20, 0]
  - [97, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9700, 14, 6, 20, 0]
  - [98, 0.6619373337462808, 0.006619373337462808, 0.0658619331229402, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 56ff6b4b4438c6e0
