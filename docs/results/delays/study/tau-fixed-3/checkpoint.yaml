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

rng: 9043833960975799831 17371856532327850514 4137898875082546620 11762844166994510072 2428584645098573992 9486955614168590250 10024692682789480457 2763119936843080232 10948446405348167653 7509519009730433352 13624918023074291931 9207349236920747408 18086078444707873345 14483618815809558061 14876363382909613079 13934519558696589524 2993851894554176727 15420688569959583406 15952834011829955578 7271330284620329581 3174268971396868616 11775760003062914567 16350830640369653703 3241122060594143672 9967846064535692076 16945743194989968139 3966050490289953545 164317031200949953 12491686061113928050 2482782014772639970 17399698133221747219 3852513132505373203 9472132459523378715 15506168801831667545 1401358003295429209 9328826325930461836 14228092830694388396 889229285279271615 9756494447435207962 12095194456334189643 13121366531597206664 16433331517340743444 12399223538277289579 16552451621786089505 12327606339934199853 4544949398017594730 15409763673552884039 8196562911151153278 11298110514213047143 17016132525459044540 13585683173646837119 10870251812868136267 10338398873996370200 3891433838223182667 17043029832536614021 2672586497528364796 3901699111745052123 7623695936551742576 14661885564222599016 11298029390591505459 12609744182754123991 12686616052518250432 2201804380783664756 13858203021356197427 5077095273893590699 17742949966410598929 4668600261013818038 18016336993577866176 3401602726278164871 9698096004233727949 16714523335572665396 8132152873605904279 9014573237125564735 15550559607775227630 4514771516493060443 7123992320224105639 7558318715956321193 137647796082676925 2718190600028625049 13590723638633779026 3370178806756615280 15434282787306854240 10347079441898063707 8194281041043812759 8371117327436630996 15938300104993368411 18140713947120265029 14195894170193601651 10539309237188006875 5055425319568096192 9354431751816964544 13058748894902274371 8518818855324077411 13214802538544819863 18150579491559150211 10929474448148895940 12594847657655385985 3512063534591171267 16745615901087269987 16758957742054477213 12633315355926374834 3416295422634959034 14120568177384587794 14057038702328412161 2140271056519511177 2282059758545406677 13888054133229540851 7098655533621880068 9557580268023413739 7560731379836864252 16373691726614356316 12895012351966808665 5325231364594392564 6768083137897590267 12295342012147574939 7932854028647949556 7938523892783986450 13017065880822763823 8164623568062335162 13041164115790689015 13564924706332750708 11291871527612627129 6373983228853100004 1331828255436477718 117576691921122525 16728251588658589947 6037088825813617236 16063148268940722339 8916619080470099543 4365364887091038300 5039796665188881533 3752880472934352405 10959820524584504941 3090495416620820920 3641491043734999211 2465023221065668998 528599249610673131 4967057254335989305 11231443829655582482 11801444551330456124 6324859891640508180 10699679608976832560 11581875176375057491 14192546369116564732 17203576312590802358 9167403912334985618 5285201686635491915 2745127213003523497 15816952493286052483 7288617062173116592 177533622623908481 14604004010261111099 423315003422819808 8394709501507923735 13246117578890329820 2889932582078810222 12308444449853635765 15339597873783579848 1261956657925447617 7201486929340420183 5620292392405304403 15306119335498372088 10422553891534949042 1675356801970700486 14729740882383457299 2404103626135337176 864222569091666495 822768177029164888 7687620895236721028 10742097029835792651 15861484609864190565 11025608308510823348 15729291560910592105 2343107139673370330 16942288535364403224 11509467689389425494 13387814981018794664 14579841430522341993 10672072278618517657 16128452742303896572 15702486690350828083 8192218481725163554 1503176757088329521 4784208040000380614 9788201554879885855 8163937951622227340 17606667792211816904 11093141297287767925 18225988287959453158 13826399415489925307 9894943587832872537 405639572210814148 4285094424873668722 2852105952963656288 12273429512187270707 1041600144978923500 9303647615581252623 10094476244044175004 4871249537682241105 16206313607256676470 7637938395581512335 8998044901206150188 8696318178244621204 5540478948628439501 15026699129759817668 17217417751020629715 914256503051794521 749311983567731076 7583201796617758425 17083705909285922428 12168180139931760229 17845754364754819458 8364978003488285369 12160154868660147419 14170303722532151549 17230108498477226181 13530827438782282436 15337168289913111371 12404074007361891503 6008115258278752740 5639821406889971286 10971253249410051819 1672960659876586590 8368185236777437598 10736173292856329521 13039894807148990688 17148542271792230493 16442552517693969006 13238455469130639472 16913474495261186722 10507375228343284352 12157556485794982661 7885872629551098568 7489345186008897403 3672896099254726573 7873088909596671244 5877232666536654738 7728850852253604653 7450265704948427754 4983289175735721402 4854161519138203806 18217222707895607149 7533628422971035085 14919733354740516752 15223970472837366358 17875381397360798576 15399882393742689732 12745657352062304254 5917363074559869677 14892390559019671175 16237933718409246453 15381145919299866660 5229590251271361718 7931788282791557619 13605144535696194498 3213028564048459171 8076013676854859526 1333896837945432427 14169231859172342067 5736763568656429258 9551198542960742388 2096078164900429106 9247175171820484603 5185896040047174558 10808418105762563003 542257641873299601 4566373607772871231 5254092014748637713 3384048176620295955 17321595218750739381 4785619051115567726 12186985755219036812 9101207525876750051 567872324927265077 971429518337473050 16066481283020509693 3499852540133056148 15532333405557982158 11324339621234706406 243868254672520764 9697879369591309083 11121819038795377161 5238624422266495742 773845834224650643 11471534203703006141 10110374528483888537 1227253529394407765 6282920207706631676 11622044810347392670 16497982544237828092 11552773062600198915 4892312056273145417 2961806161485538995 11443356040292964296 12485724479865009070 16868600975794383760 14890868693568660323 14350248390910691895 17006218368250937988 15588057010308522050 6702299111116165231 2378763489291539257 13054701082458632504 1222661879378205614 5764543187361630170 14833089303475640838 10043590517882882612 1177749790640705840 7623351754442090244 16195573777945050525 13548164733449511473 17550098083747814028 96
next_genome_id: 10100
next_species_id: 167
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 6, 25]]
  splits: [[0, 7, 10], [1, 8, 9], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9748141207512848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8867531911131654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7346295493356854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1509130862629147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5151504406774805, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.959929424033185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0066347396032096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19173040177621098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3786710627822973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9105021055887033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11011258591749128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18598556333874794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8160713279370126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0966831486251636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5258756485876397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7543934438661424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16746554406206932, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6473147366771943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8561169362270702, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3777757731417895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.287866222669296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.50525833336674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0523265081569253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4878925732127149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7487749731387178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11135849066129294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.017035694555613712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5258105515009793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48600081015129915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.123955256656942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7449114627271654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9247305619283317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.262732290455985, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8563711538247745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.60222129742811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6433405316224732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1754129557687642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5187925583438784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.265932310636893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2102660284784457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.60222129742811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0066347396032096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.186195957017131, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.97236469195743, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.840965645021971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.235992665882146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.041138014731549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4301317493754971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.062512497794639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04260119391634473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1868701764178398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2514445256058964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7992139123642387, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4833334443870845, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8915952046842253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5504735148043478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24008038277203927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2650132584130544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9748141207512848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1779313684931578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9454335918883234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6816408915231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0938385369241468, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.119546794805054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8039865292394547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44427903023400905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6725245794607209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08777205185329029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4248004916233675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3202920331510378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43194559048484354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8742136545683596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9380815280028736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.160443880821544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.073348476016423, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.60222129742811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5389625950985311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.815719605834401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30599610395003357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1227715062525774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3391677274561859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3812824995753441, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3766999037588393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06554545596396767, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.835493731020102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.840965645021971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.902073351946452, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6626941119645158, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2654940433217572, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1018626935980746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.391910455741132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8518444192692282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.492155384586529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540904492501547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.846004462137909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0588214013613448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2809070954021067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2978040278177259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6371476109459646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9725679014672345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0287929251728336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.261395843671569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0174193072297577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37079282950870146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.83591649346465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8377429269499195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.001757705012308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2838497782492517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1835528403401248, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8795476120302257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0033977423240101057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.871745793348246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5665411889597478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19659238220298475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.487432470257788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2557264077319238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.298616378485476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.214770283269492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4139595289217528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0254601596697508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16431399837970773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7530863083763073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8519614693520198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1668802581121984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0724177901045255, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30865305016098377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7170204189999774, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5803822292790073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24701219774999544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1467097396766794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.08475946142926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.54865830797777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2654940433217572, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8988088535241183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8700355496680559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.610673037575205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.171844093518015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.540904492501547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5275371250489951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7083198304604821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.144693608355694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12447120043166231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.811295378947128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5625422062286016, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1711506013107162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.298312132089462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9496033450010553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18484263572164122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9775210772509608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.023785688784208614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6112974268843521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0410501479227867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8052917273634095, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.028341333330870716, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2654940433217572, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9622768664346688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.341040557524133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.2508093239265206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24374630024541133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4899199386891127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1062966923906496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4250025606695058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12447120043166231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.811295378947128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.42555439180421617, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.956790415190179, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37079282950870146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.5274662249652557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.341705831382909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.059991233579799, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48288798268887234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3309015346505984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5275371250489951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8222696615746083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0273158679355516, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4419680363856249, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12447120043166231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0154162947822376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3073533199690393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47684045054222346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.153003669056148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5466709549853124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0521900323982156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5275371250489951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.297061277638536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12447120043166231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8301173690444998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6014986864542814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6822970526965655, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.69626559656102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1898379085267043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07636278701018662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3638380053680843, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7217827774771892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6568263708449236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7058281830830766, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3775326064770566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6616356674722206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8518444192692282, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.476257024124946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.838883178296859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9771406406465823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2562188321681386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8158769587946897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.879038737244606, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7485096995843656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2307345902004272, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5506565970430763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32054578055476757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4699436042715974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3039876952662315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5506565970430763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.735797629419015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9390974893325805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25297413964525317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4699436042715974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3039876952662315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.023243086068732, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24647768543388726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1676919785970736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.335164587267305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5048966381324644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4674834418249323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.057934889066017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.631699682993299, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1905339272013611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0616579025482193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5154298080971682, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.742832429688878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8722334574811486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.394904882896473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2311677726701025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6897078544401518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24911097015438216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6086263801214895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5154298080971682, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.835396482085236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0547527778110226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5925548343611196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3523287396646653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28303806390725517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23313252540685295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.76449674596805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9366282163838044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.056369067144254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05087201666494923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3039876952662315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8310276307159427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9687265233442641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.241355009213941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24718032541584006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1289702222011835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5682389965235586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.206488613018396, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8314793252300596, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11255220021283714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.740353910388011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2642296044169936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.936821109158723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.111705923889848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3212444646592014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0366755270664132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0173445289865857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7194586679948234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0131037064394532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10268665570724347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.937824723241159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4699436042715974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.936821109158723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.111705923889848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3212444646592014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6706506219446159, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0366755270664132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5123746652204046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9130194763824501, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2832924848556433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7399284414657135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9527683729257266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3758665282941538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.936821109158723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27946058735446044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.026614721583166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15366427146152753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0366755270664132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7937723269628385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0131037064394532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.049807436002054, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2942674448140397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31909076166412453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.050286116025019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2472818430593633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14770327148651644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5613531653501798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10446093003056214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0533479604812257, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.773939640192654, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.564939854337362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.056369067144254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9944822440315655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.936821109158723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.259934896194194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5171256757419356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2064269476008462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2313523216455975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6203407309200988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4426135824520834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8727324626003647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8074690451170468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6148369487412675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7586016047340497, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31944918377031534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6995963379501875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9944822440315655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8548112022226503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9628148532911326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.111705923889848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8460899556720372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27837127649902405, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15803269234856132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38707361057923984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35641262662385187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02758787603358652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0131037064394532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09866184263860213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4469009225857905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0561220424232785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0640251553048363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3039876952662315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.709614203557293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.111705923889848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9687265233442641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1369438439438001, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.192785778082152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.010452139366555757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0173445289865857, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7194586679948234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30011524395908473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03118526023637047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4545563052202851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.282200557403995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44236311750962076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8993568452461664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12899291947715041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5496207907505795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2114817750499416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6814447097773028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.270162048768229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2149540284839948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03029931231717581, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4111607289960535, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7159514245367449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.430910416754334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7556776210871692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1440865048475206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9496870231052901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9125414093414905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.25973444192839845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8959177010450194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48237087701365683, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3518669120834113, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7508560611821484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.192197489594126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6561164827113526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5004877020901577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1307175266065237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6814447097773028, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5256033811227268, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7324872546303538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2149540284839948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4186298825742821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3518669120834113, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.057899983786661724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0595014783597247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1011979808838444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0055512772139528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7009689651611377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.270162048768229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0920342462942042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.269444657721252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4111607289960535, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137181004007919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6760713794075235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7161694233442284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26353558056960136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1011979808838444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0055512772139528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.062969207972281, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23457431951014585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9779782148900084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4108654546812905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.309253987303574, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4182438178382346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.406659557883458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9015128502925974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8359578804849511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.438375432251397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7065493033424086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9316050615654959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0055512772139528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5283618632142851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9942285189402416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.780354054627573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2712956935908477, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2484665061447302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.77937142826729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8157574466343626, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.939594040619375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1011979808838444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0055512772139528, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9459372803205586, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21672748156685173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.889527390919689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07271934272853553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8974249260539451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9313053993164884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07608835805769726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0001487963884026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8394596404990325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7442214544919334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8959177010450194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.7935575217747983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.270162048768229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2149540284839948, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709372623788274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4111607289960535, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.060218765641492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09230024023094806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0063397867903143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1209635774609668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6268875188431366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5072428939384088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5496207907505795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4974656242094868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1392190910991395, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06010068291468201, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22985339145344863, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3091442500550806, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.733818979535448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4111607289960535, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1648900675656901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8954925078208884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0836216967052763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0328973530319188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5532968694929072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.648032556364732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.211561030447618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24263139922520294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1648900675656901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.9194529475529625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.426333269388069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6307891904978519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3473987743901237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06185012541070101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1518927799282369, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.648032556364732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24931284675999654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7138482777571562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.414736661589731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9781183725498737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6311642126057202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5532968694929072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 4.033340777399343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9537819362043765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723973263904144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1231822626567523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6614248051569696, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.869607443299149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5741348675235225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.588275238298642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24476508646235706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5931261476913305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49342109700411124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5532968694929072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.648032556364732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.881541179678377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03165099473239852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.528652575575779, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4044940119406471, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.069073294108971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2746213111605985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.060606676778262945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.000013117390657, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5500759839017444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.842134292490869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13513368672733406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7088372066714861, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6613343704791941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9556851589842736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3548644763897418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.991153416631133, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.30364713706654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9685344818275095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19204816899627464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.012754133533541705, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6449260863000033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9430361283090124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7626644375370658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18933047220286425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6988539700722323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07330924366328317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38616740103043123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.854183472418493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8381222650518745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.005162306937513739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0764872186533876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.708112739167747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4687206955154206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5272167413875977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0061485697324075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3145554628823382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29895451008251805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07718204333218348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.021334347426384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.006015830599798988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.758666781044227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.869607443299149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.378500731010444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0420422093261372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5532968694929072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9591357684692172, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.393512388564791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5698969836227885, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0556799215024157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8969046003997806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.352980298346772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0907921980647854, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.112763832139305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.345664305918389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36169187222243177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.00010447148639236917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.755049794537225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5022509349881312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24839108298276713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7492513467732097, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9350920662395754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1135817567561825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7974073901821614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.94856052996706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.732346885895571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5832979288196048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43752220762658456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6108566818860777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6012451984071069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1546885936124924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.658450405738459, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8982186813109836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11088282923726167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.650837203593249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.394122395159516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4788375933459834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4859975316361274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6530998834358984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3194570367562346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4360510340398862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8166366374719323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17528755648179178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18754165222484637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.192415698669626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19388252756255087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6537474299567485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6471965768201335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8437558229681835, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.011655159550007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7234861064181621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.088093495798337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21173873848092217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7470701233529693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8959029355982997, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7304342136849906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1907685959918466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21173873848092217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2548514162215123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5601977481371136, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5541735086761574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5851472651852725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5039409047922703, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.340058432459714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21173873848092217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9357728199327842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30170273045556184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.478429781653694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1907685959918466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.534668362283757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2343936113793647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9029784775786809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6969601864739577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.980192728394752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5154222493451551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.5679792960629255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3348510106273497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22572539940284303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1244236062240488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13128480110885743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2501391111157636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.111067536730633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.369127097184041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0984907359047018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45348503236875937, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1907685959918466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.057279737597799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31730023848803385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5865490758574785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0996840567874457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20203768821077528, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9714752945498746, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.347855755647865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6848335924608873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25004613656924846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0472353415096165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6058956269795917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.102731242288261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2523064487550624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.984273669139651, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5281188266124976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5364574275187235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9163753091697175, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11514202182534339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1676715008617986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.191024587027305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36431142711108966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38976530021034167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3108356325070567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7406006081716447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.18605273663435, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41076772239301074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.316873656916673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1907685959918466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.583158945798241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.228729214675178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8102177981212018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0180618677177176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6501180052246731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4564241670622169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8344206744486907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.004530740786613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.393399072915618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2085702771296933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.018735876452537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37822893608171404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4713833810508061, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5201228296808766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9394569693192291, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8363332403415714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.171183382667104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4218240041616771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23437828668659577, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2003655877577517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9598027766110039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5214466211712867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.040462984979839356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.047013822041493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3967330595880452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.825983744001569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2065452891265025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9907368541570363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6672621783560446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.766949739605849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.377641532746912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44804766808397045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7425958546755745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.447825367672599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05898685454175148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1572158317725463, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5495586330097691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0429780608772603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5891584084631727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2944828640994235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8280954869850221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.404604829828265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8435897063509135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.208352287432778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3965123172249323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.225259458826275, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8160070358787372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.9295284264041275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6303065783102637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0033089702306035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4293273346658586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8462025373761838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42054439256835585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12281197273219946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12944761620064094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7086191160642018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5596081593516016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4703969563298083, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2022905081046074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8787871212159538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6286339259339733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1003525789487207, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2008672262273032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.280093918354723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.575067520574846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3099088089224566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5167254596468155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7275352700770412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6344520953672559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.58887887095783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.027693427153233363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8254969319369767, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.898360266188458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0247565704049086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.69516743082393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3955113983859687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.88611715406859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.706824070530027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7319511856826991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12101077710216583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0774139036218098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6093448865777398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0238097593219675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3359848484200882, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5721606688592129, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7204284275113197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13105371555400597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47686608719869744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15058474922026943, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.89858736224016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2877941081063446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08760521148809203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.408741013281956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7116376950105416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7709179293339543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6283065866296127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6045166705122282, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.162403232871332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9382446712314252, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5126418821050696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04813761631103497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.014625778821863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.442440123271483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4868075340002886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2893591570687364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49112321364986905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.805153370785076, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2906549927921498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7785804939109716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16537805183934676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9517362375086351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5932490423958097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.603642865142928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1864888863642546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14332184888331034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42062339135610516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6617716596696842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.48866160515104, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00012498279576625415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4031449248953583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3460522750102366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369398642370734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00012498279576625415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.183031571996784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2803054110742644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07319060776060371, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.89449368525844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6365622268287945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.268504130864311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3168426574456746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369398642370734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.49679115888072267, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8723809998993115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5308195021375092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3847992953461513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.485488009296717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4031449248953583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3154168708219727, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3146471990427657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8938552327170123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27019675966756673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.012062115988668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26388824624956597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48870836990081884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.255400201017208, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9513884254474367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3113829943262576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08079893078747971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.211723952398013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2600746582465678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19005629155800868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6729424076636805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3604493737343547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3226538444089337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1081628332444864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0008604667700056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.369903398921135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2384461414775907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8548617449338276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.210401714433506, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.2248689805021895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23833070565630132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8355038133513972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28484742135748564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8178431264776718, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0594284951091355, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8938552327170123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27076403754319545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6268453953586528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3226538444089337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2367450829626923, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0940040997963587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3460522750102366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16622944636426892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31148247897489306, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00012498279576625415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5579696191349077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4031449248953583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2787217836790337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369398642370734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.211723952398013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.640195935638997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3978610931583395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0642594171509314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3361274088160446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.987234142326597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2365535091843247, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8717135250148897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.211723952398013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7917568537387342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5457015273538454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7485307105857916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3226538444089337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7618317048810865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0006143400992356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8938552327170123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2005319882087515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.726062061984351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.211723952398013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2602123687499365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7917568537387342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6539356818704276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.740557035020617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3604493737343547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3226538444089337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.285511230867297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5060851094599292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.623114532756432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.091786833156662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8858302966680358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7258351639768745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2930600604172635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9783846918280266, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.013934929970144866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.944127245463852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6002925774403503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.00012498279576625415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7238236611922779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.661608261751038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0863435513693448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3998832667179071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4031449248953583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7452435509883661, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8226399384216014, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.594937411382106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2498567074486755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3909670018741354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369398642370734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3128517736151235, enabled: true}
species:
  - id: 100
    best_fitness: 10
    last_improved: 74
    created: 72
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7671873687809498, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4766026665103644, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7983251529416275, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.02340057099669, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4233859026989004, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04058945213314863, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.791749294587209, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.04931442212693882, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.096389148926935, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.97743409462135, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2573536354317201, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.31730141092056, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.23347066656242488, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6691448594740093, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9101480663897896, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.352210717862064, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9694810192694788, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8069147784447255, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3487284976292673, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9066707860922858, enabled: true}
  - id: 115
    best_fitness: 9.278700980365832
    last_improved: 91
    created: 80
    members: [10012, 10013, 10016, 10017, 10019, 10020, 10021, 10022, 10024, 10025, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0839534128732526, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.042762768871779, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8812724105699083, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.438702763439097, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.707477523521885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.23645975411902637, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.446306915776174, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.60996517487714, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8169798329159561, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6414269851795735, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0372955800338013, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.17480476059777905, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6024322510250315, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1178015540532362, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4855629556882681, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2654940433217572, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 95
    created: 81
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.44642953699085786, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4447529957393757, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.00954682957746783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.09056850207178, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0988201744351844, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.17888249033054, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.887808671399997, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2744055535508476, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.12783839793378304, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5747598621251224, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7787095809789919, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2214105207197763, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.862593582840969, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.16321779465751796, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.925232495180811, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8004378772613165, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.38725280222238906, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1642367721947942, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7531057857820177, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6626918488258222, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 83
    created: 83
    members: [10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9992
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6804590083723951, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.540747434265916, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.18229197585820012, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.9247859556071414, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.29480915116273, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.07044783514896391, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.14192156746379037, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.898408030456774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5744208997210812, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9032368379393967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.24609750766225807, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.54515072781604, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8934797981278386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.7723302978945559, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.721677589043743, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6275038459850957, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.5160538793017677, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0334542167805687, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2482537264823821, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1454325049630452, enabled: true}
  - id: 139
    best_fitness: 8.608318368858571
    last_improved: 94
    created: 90
    members: [10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9166681846618685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.929724661664034, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.058270722457307134, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.53741251297346, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2202429629657348, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6423076087225814, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.064643695198688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9787914588412265, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.03798852099328602, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6640418652111801, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1459469702609058, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.181097790419118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6209448399934008, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.25733091529561974, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.748909007641468, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5551563969781388, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7006109716653175, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10416504944906707, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7931851004215413, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14201144504702, enabled: true}
  - id: 150
    best_fitness: 8.183502628226844
    last_improved: 98
    created: 94
    members: [10015]
    representative:
      id: 9953
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7173505637894784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.815191786070235, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2638093664984909, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.177206904185086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0943856266756196, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.797340060854114, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.8459396812171023, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6057669562186605, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.013232340869431064, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.06928086085392016, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.0545986007205648, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.00034365858925933246, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.06639572810397554, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2775096728135718, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5407482896009315, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.02452909711576079, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7253908000808114, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.938093401920802, enabled: true}
  - id: 152
    best_fitness: 9.792165277002933
    last_improved: 96
    created: 94
    members: [10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.460296036867759, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9521191058303398, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9098715543024104, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.3839799170898197, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.2630283608457273, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.32233147585331423, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1196749307542877, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.015285382863378, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7989155443839027, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6324219812218941, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.03866284006775347, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.11346398607172398, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.374164616914522, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.486730978090266, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.273950302308778, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6087499160777474, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4245501756361585, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.585692309456208, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.730936155124233, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3177236246177217, enabled: true}
  - id: 166
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10014, 10018, 10023]
    representative:
      id: 10014
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0287929251728336, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.261395843671569, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1485202490173455, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.398163389045361, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7456529037519736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7034433784694917, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0174193072297577, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.190865423936774, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.37079282950870146, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5982394547542106, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5012012162426482, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.83591649346465, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8909707163120464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4080458565274727, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9397521426746303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3481366573534521, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8377429269499195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -4.001757705012308, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.2838497782492517, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1835528403401248, enabled: true}
champion:
  fitness: 10
  generation: 10
  genome:
    id: 1019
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
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23738766342182727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6121776693779641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7305145595208838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35561434686960847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.095066330533081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32713813465812336, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34324434629635875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3600629539303637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0149754883689497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6338832499544682, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07065024141162929, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7767862823680958, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05437192015490694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4139915994646297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43707321830258655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9638835516076394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24076604939083363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5192450286464723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05127577787099993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.35736111396734166, enabled: true}
history:
  - [0, 0.576933173137774, 0.005774171673362179, 0.0574036514542625, 0, 80, 2, 6, 20, 0]
  - [1, 1.8474034019995638, 0.03221015374551827, 0.2005263943632044, 0, 133, 5, 6, 20, 0]
  - [2, 1.8474034019995638, 0.02398406378845308, 0.1857426583084948, 0, 200, 7, 6, 20, 0]
  - [3, 4.269560574765351, 0.10559272292002209, 0.5914203899067032, 0, 345, 8, 6, 20, 0]
  - [4, 5.193946354302183, 0.2475251674558329, 0.9728122897101118, 0, 407, 3, 6, 20, 0]
  - [5, 5.193946354302183, 0.1321791110059066, 0.6665926416959651, 0, 500, 4, 6, 20, 0]
  - [6, 6.8449638571436795, 0.16816323954950807, 0.881863940833344, 0, 643, 5, 6, 20, 0]
  - [7, 6.8449638571436795, 0.13781899647129714, 0.7899663195136845, 0, 700, 6, 6, 20, 0]
  - [8, 6.8449638571436795, 0.133873632739215, 0.7631255248408316, 0, 800, 10, 6, 20, 0]
  - [9, 8.907504366692091, 0.8431604121015084, 2.1571921625819845, 0, 947, 4, 6, 20, 0]
  - [10, 10, 0.7408640134744242, 1.9675897923909966, 0, 1019, 2, 6, 20, 0]
  - [11, 10, 0.5017831463513999, 1.6415590655311398, 0, 1100, 2, 6, 20, 0]
  - [12, 10, 0.34325841510662747, 1.5715691117967518, 0, 1200, 3, 6, 20, 0]
  - [13, 10, 0.3678800202670703, 1.4525440919036599, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 0.5752552925872358, 1.875282348139433, 0, 1400, 8, 6, 20, 0]
  - [15, 10, 0.2792161592678718, 1.417226843768718, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8975524816134366, 2.5916655414335716, 0, 1600, 3, 6, 20.01, 0.01]
  - [17, 10, 1.2270262937600513, 2.937216212751711, 0, 1724, 3, 6, 20, 0]
  - [18, 10, 0.9467310446732868, 2.4672590322848422, 0, 1800, 2, 6, 20, 0]
  - [19, 10, 0.5160939454023966, 1.8966315531826246, 0, 1900, 2, 6, 20, 0]
  - [20, 10, 0.5154648368523356, 1.9345678991244417, 0, 2000, 3, 6, 20, 0]
  - [21, 10, 0.4254863227183949, 1.787805756452948, 0, 2100, 2, 6, 20, 0]
  - [22, 10, 0.5784012466472341, 1.8432367283145161, 0, 2200, 2, 6, 20, 0]
  - [23, 10, 0.6734186822030641, 2.0666433537111777, 0, 2300, 4, 6, 20, 0]
  - [24, 10, 0.6693320285091953, 2.056056341413105, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.7579531423080177, 2.146689210160968, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 0.8612319661006776, 2.2508427210796778, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 0.8862151187325922, 2.0401210949091384, 0, 2700, 4, 6, 20, 0]
  - [28, 10, 0.6057001397878544, 1.6816436110580675, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 0.6706870079096328, 1.8349850272831087, 0, 2900, 4, 6, 20, 0]
  - [30, 10, 0.7276776478579836, 1.841419565361886, 0, 3000, 2, 6, 20, 0]
  - [31, 10, 0.6330385434564527, 1.7115672427697826, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 0.8045433757411042, 1.849565843942251, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 0.7459963552072993, 1.8311011743640901, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 0.7860718118580321, 1.701059201105722, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 0.8099837057293972, 1.937512492085256, 0, 3500, 2, 6, 20, 0]
  - [36, 10, 0.6394088393472775, 2.0461875121935114, 0, 3600, 3, 6, 20, 0]
  - [37, 10, 0.511523993227468, 1.5980987123093784, 0, 3700, 2, 6, 20, 0]
  - [38, 10, 0.4781461602660388, 1.430937424092605, 0, 3800, 2, 6, 20, 0]
  - [39, 10, 0.607376638477717, 1.5899162532773117, 0, 3900, 1, 6, 20, 0]
  - [40, 10, 0.41884322322339707, 1.2945364494427245, 0, 4000, 3, 6, 20, 0]
  - [41, 10, 0.4880304141133439, 1.5225577750259893, 0, 4100, 1, 6, 20, 0]
  - [42, 10, 0.4204789383590295, 1.3986223279506544, 0, 4200, 1, 6, 20, 0]
  - [43, 10, 0.37117594668127846, 1.3039311741789852, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 0.27083868885734247, 1.3604658237654899, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 0.37994331260568404, 1.3230729414996256, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 0.5867007905637606, 1.7882211327562705, 0, 4600, 2, 6, 20, 0]
  - [47, 10, 0.5178257667814534, 1.7181426237425177, 0, 4705, 2, 6, 20, 0]
  - [48, 10, 0.2909742276193818, 1.4397695933100219, 0, 4800, 2, 6, 20, 0]
  - [49, 10, 0.35838682337359595, 1.4863855844083156, 0, 4900, 1, 6, 20, 0]
  - [50, 10, 0.5544730438512491, 1.6801865132263167, 0, 5000, 1, 6, 20, 0]
  - [51, 10, 0.5682021508342141, 1.7435511847351997, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 0.45555576817676846, 1.2928600359645566, 0, 5200, 3, 6, 20, 0]
  - [53, 10, 0.47637334114352337, 1.6733288828691917, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 0.6150712413381015, 1.612601065840255, 0, 5400, 5, 6, 20, 0]
  - [55, 10, 0.5271287499900538, 1.5182682686855589, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.056846717997615, 2.0147860669225603, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 0.7536315744323207, 1.6254414377972426, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.1469838802164674, 2.0904907628813665, 0, 5800, 4, 6, 20, 0]
  - [59, 10, 1.3002874170447982, 2.361815021460399, 0, 5903, 3, 6, 20, 0]
  - [60, 10, 0.9262354104766447, 1.8117350986542784, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 0.7615598896319176, 1.7861192949349363, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 0.45315978934377676, 1.233038631860422, 0, 6200, 5, 6, 20, 0]
  - [63, 10, 0.7559274454826216, 1.543751305234479, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.2710874569803783, 2.509671712287831, 0, 6426, 6, 6, 20, 0]
  - [65, 10, 1.1164107127616438, 2.216524103282357, 0, 6500, 3, 6, 20.01, 0.01]
  - [66, 10, 0.7765439984266869, 1.749693007263402, 0, 6600, 6, 6, 20, 0.03]
  - [67, 10, 0.7868916476100426, 1.7803499517132277, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.7194622551956594, 1.5232087234037288, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 1.0826373829248568, 1.950702238273151, 0, 6979, 8, 6, 20, 0]
  - [70, 10, 0.8738544140806368, 2.0383989991822786, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.160592382320798, 2.4457341102627614, 0, 7100, 2, 6, 20, 0]
  - [72, 10, 1.4231789579770058, 2.4168770544747735, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 1.1121369802691374, 2.2761492449326166, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.7166295961575024, 2.77292767431986, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.278345860245232, 2.53958991164155, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 1.6754631695230342, 2.9543913588259185, 0, 7600, 4, 6, 20, 0]
  - [77, 10, 1.3915141005762428, 2.662982240043673, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.1065214777754733, 2.0893601129676305, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 1.790184888084149, 2.7005349254754685, 0, 7900, 6, 6, 20, 0]
  - [80, 10, 1.133931744874273, 2.4477779507321245, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.5592027037427119, 2.475782296111622, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.7943671440446354, 2.876048341139385, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 1.4478899348229681, 2.427900753374957, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.2363330283511536, 2.3962470245205476, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 1.3683097105396242, 2.5959520114377503, 0, 8500, 13, 6, 20, 0]
  - [86, 10, 1.5783662377304224, 2.9284686517604483, 0, 8634, 12, 6, 20, 0]
  - [87, 10, 2.124158886391421, 3.3827442821193174, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.4007696469355542, 2.8345672995605145, 0, 8800, 8, 6, 20, 0]
  - [89, 10, 2.4266670318849863, 3.4124316616487858, 0, 8900, 5, 6, 20, 0]
  - [90, 10, 1.4309404375344392, 2.7899815975035396, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.362778322992389, 3.1095834588354676, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.745352437619312, 2.729657475021017, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 1.8808717302198192, 2.994075242126154, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.2125182180216902, 3.0346212915538326, 0, 9400, 12, 6, 20, 0]
  - [95, 10, 2.356704452314036, 3.482910245657509, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 1.8101896365243655, 2.981569913812479, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.943426719600123, 3.0058736406803694, 0, 9700, 8, 6, 20, 0]
  - [98, 10, 2.4947849065191168, 3.3239164527262504, 0, 9800, 11, 6, 20, 0]
  - [99, 10, 1.977115901690074, 3.0571348925227384, 0, 9900, 13, 6, 20, 0]
# checksum fnv1a64 dbab96ef25a59c9c
