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

rng: 9526105097080541835 13567746133291404011 1603791164149986720 3183014256662335835 11000824131025819627 13474832744049090993 5771494177240645318 17548037415671240689 10819651418068525074 668452097763522663 53212319163373153 7035024318972588564 16647857021031816064 14696907227873132124 5103015627076572166 11211570197112524149 16319474478627050202 13718259744791981497 4118025164421964414 1849395333080156523 15220575891043148304 12576642016387048444 6648236538652929320 7672151790268609049 3980535167254343091 12241654370753656347 16684834937962209875 4144558782553076885 11781876490683988348 7830266653505963917 3664264480895309643 7551997341244554044 336179193616257238 16782458380867793393 16338751729173015010 14228327149638484612 12754204905039860965 166978295404972632 12152915413629479200 17417018886754570861 12136118977268232678 14334633204132837540 17291468403853398690 1505715714074948219 6618216469796700602 1048531641839838801 6928212044965645574 1860454668107221918 2583596651315460796 18376155194672281941 5011100258810290292 15014076306379241461 12358308070141848660 14443259357111853948 5064769439820982219 11402079124835840421 13912716153432028600 2487484647009309499 4738695551814639727 7013293690603919045 2007736367470940735 10599026811957321823 5934394567402015861 5316880173182429390 17123524934724599471 1605071829238822065 6838019801402198970 2261763965394789132 14272728657420522507 2766261371638890589 8145144693926078193 10612006889546633719 1493617729594873050 5036653331399223388 7798686683578418042 17908015692401837960 15812927592580276932 3499526782061104734 1582924429631148407 4276734269740060113 5164884626138842959 14178813661247275689 15206221753297525359 13834487718708554563 2718053160397565029 16075074998246245687 4685344645203226594 37577758269787975 8962091814264650892 4910207858863265153 2668388277759875170 2521230296258356553 17625780625442969883 10302132384632619034 14739165441898458302 16530200967698063737 6152855447004278234 9558301842136040143 4059931035537054356 500608520083545157 4939285056432040995 14292719495415393193 6069605504765918923 12525390976498787428 582129781199702558 11221452322706171043 9996194529983224328 11368299657466092028 6945382203722291661 3692605552132372278 13033280018973401851 8852119333061391655 6714153548727231323 4994229175761599375 15240148332866628199 8725412744411731878 11809525981312454693 7204344629234063235 3708411088316761257 10942736929564528838 922257322903352386 8586662586839496396 4793751769083666472 14000204034456532734 7669325538428092163 7910122379702158682 14936895978558685707 10126152110731275776 14091300616881507709 17938460215191090040 12411725283160307422 2935834915344884036 7451269228506102424 5242607604192348022 9455518853381792295 10968646460938943139 15735491134464951033 2619691341544389579 14602422195078410537 2652727382821869657 6995560701223307601 9493700013446414763 6253224165430831831 14909302618800292204 15982689219703110964 1683067944939326925 10339690551478232041 16592015059157851877 12092214999841285749 165508820153722656 14857345558850154117 7024631507623017760 12714077930596145459 6877269424221079573 15584509427740430765 9621610083645822310 496402027266103753 3423443583133797857 281100306242108926 9616533135118930346 17295239007600342772 12091761874884474033 1142777591595237027 158646120291945541 1851558042102574010 9185134632027562158 1818308554024289058 6350485693192526486 10461312833364820580 3588324975751406814 17017629362439290775 8081054858886130996 8428839385950115901 7795472654335060630 2371784637163003055 4117833951726735244 9943724041945870138 5107747030454041364 9691839372322076395 10954955560958038686 15137739874033593690 18318308875301546254 4912920099077826484 10908069042655966912 17185119124499917604 286806388933470740 16196273126368782118 6279053260362726589 15364035584808599661 14200234310795061899 7183043212505724368 15786110979950741588 15084378864519145508 3560754187544299792 13938428706691321000 8155603393747740557 2556579868360982446 12440694519362893596 1333214662783161892 9706285704532554822 14977139058296339092 7810968261808964631 6292503611757498341 6075930706909641103 2718938081216827121 1716651730067474973 11702564086506769048 7668336754892510898 13843294091849695774 4710182013691440677 9824794490324760554 5317843597987930018 3584462785129291023 11535744136393893513 9690485581954902473 17523834178775126719 5405951305990541219 7883676520122339863 16378809808743313454 17961086746896130778 3058534028006498363 14601753198390612137 8305748194600682198 12638981470346765852 15864950590316064007 2159885546969637921 18180444072755172968 1378277036451569213 12609238293001248980 102424808616128849 750868790101302511 10329245693909689343 17731877709680189418 9301547436749298800 10077919185714953777 1757986900125045557 673589313444151622 726280885982947632 4882976691449153727 9731832609433686351 11710829591110131430 7649461069527554700 10724689870373394761 14742038455117439527 10922838336380619157 7594314524507168735 17042756835190471095 897881581400636708 17478787526503987390 12442476339820013644 940542976661728985 255139842559780091 14363475651971969458 4891798618281545510 9100406307340971882 15455030328738571619 7141489052440553949 2931585131609077831 14359125654298829983 1515393819532547097 8423762823651376058 14800675153218832607 468689511389894988 14116881603259592075 5018073263544697495 9849751709468780305 10651081091998952708 11454887338629851075 5407671724959228333 4899539879822573224 5587068878495465460 1998447939858004407 17145633248544449937 5862788072837346230 14932187575106539359 6182064581597264425 16697903800058258762 11059616201353620997 15351448727313022697 12107212980052458994 7200986920597516533 9324627142310902245 12607278848404868468 16169325620837622211 12102076831164141779 3641172402666644711 5821780375852484132 5520937625381629402 14238962680123119610 8727241756164000041 7848731074855821413 15330716009909024662 6677399774861109857 12997402500909418481 18427696935617449669 11258167649274732087 11529239765263906869 16135147814098590775 4516227098248178855 12904390225253203289 6186724425159692093 12461347577530458807 17220075683113106034 9718963428703111468 14861485766488086352 685341548698451393 13142410180141390988 8824679751476420129 11677378315423687614 3361935287417645537 9625063614341842820 1579837684847969738 274
next_genome_id: 10000
next_species_id: 159
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 5, 23], [11, 7, 25]]
  splits: [[0, 7, 11], [1, 5, 10], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.790956244345895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0053567095048206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8699264881893858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20368765091965157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8767905713542816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8029608878586518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08451032910437095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5426780810394107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1954030054254599, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11870367479942434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7238058576298547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.790956244345895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1240595733546095, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5513408803156962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0944835839064466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6498919569161883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5518153489468542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7121899183474705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1655624453483343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20513752420926523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1699658074412862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7799808633555516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19616300565019879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09341009442568546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5315653169739436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7121899183474705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9074920014049374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1071737752226678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7937995567035947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06393406120253098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21678123464901883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3193712113296752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7546430096590993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7041350610900816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7799808633555516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06118899686056269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.031011663761691066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.187086438659972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.061767728819891454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.220200193915233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8739383724382397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1266538793070944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.759460167250589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04996867259040888, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8543573610160974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0871994441676787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9768630844804564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5721257159605305, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.581438491038184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15295846878715302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4451697981824454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24196713012214588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43203627567064273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21301662010923816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.161057896966831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5082640385104575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.145936708915789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1956278398718057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3632471459570221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03330831447726322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7799808633555516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6568010375829884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2402902368976196, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18670456981343397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6925141694660584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7618493967373979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5298444073767568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.403981145334912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3632471459570221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45526574307098966, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33391626687231263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7799808633555516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9216450670901113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7596292964223308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1490834305634503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18203783989059585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.074137607552927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7121899183474705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6702184893324165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492423607270167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7650537190568034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3632471459570221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26150651427892035, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.195304947312571, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4977203625359932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06626574691382428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3696141494518699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9220220166610666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3632471459570221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3106775750058016, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.201618623439949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8780796757258778, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8976104877695814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10986655737237777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7709615647437902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.698478833726886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23887386461542034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1457482555670238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14696468797656242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.318614894343714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9692028570224082, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.839420577634094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.015990528623210543, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.311627077133688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29202694499852166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4060454967849021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.056883790200065676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4485838671422986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6232170566487016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3069082195404196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8755796463497232, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4119257342346974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7277758278086811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8044381238066849, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.923649655492505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6100266372436829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4060454967849021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6662447590220841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6232170566487016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34513750353377787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9894222801931873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0103001740565514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.346703864406156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0057813104915863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17193201667283198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6741505023705323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05635884510092807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.943956889578409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4642244278439553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.34264178734259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.028210387825312155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6928204348797173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.346703864406156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.367535536008455, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.064831977541114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08166684762600157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.474588066251672, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.638627380559619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5965005944855533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6100266372436829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4060454967849021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0252566070566305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6232170566487016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9171493070060792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0131210512049167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47380471787266226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2525748006949526, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7504837612581071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4168472013630105, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1162183251159117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22322473853783698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1923762751791327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4361054509096343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6232170566487016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7361891047630791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8737243415812572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23066526288777303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28942304806270236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.91177026744923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495810818396045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07495486152407393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0546453373322797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9298498306508094, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6444846014537422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.108165887514494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8981320945985067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.433487207196071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5447400654732477, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2111559613199026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6924184008837249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45099407185554896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25827189201627077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5701104069406724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4485838671422986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05271657298809196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0652739376361366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7000074197572934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5879633289759416, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3681849623258411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.39611391161248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397267021068703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0255287147777823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.5799106575983264, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3923354684302486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6621731136705886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7782697253991504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0030936332424156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2638022175604179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7352250976528247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9931930645631437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7924032934983081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6995209486968549, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5528218737451571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5608728418440564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9758638797020434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.655901751725939, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.548654573189524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9968843507217753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7898573325870017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5327593706782576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7054173366410137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19747426753725725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5311269971104743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8758331773186987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6344182305210604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2028458271302915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.911001575569185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1375100369008544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1021966354255891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0371425888162595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7203665381915156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6175758570517634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7390612917252957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9542474535657312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9072472793377917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5847335488832845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9886434364931664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2982130060311069, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5718443438841074, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5180357551194968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2536036082726043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4581262665825012, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1923718425769876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18991827781285947, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6934032745972173, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5412237750521461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6524140476633398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19608063175571033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02754732105087576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03532746651846308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0067948648898062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2690112161189915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.131088933224058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2127627857034635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2462512442844494, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18496636542945832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.028450228846766956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8306998424612604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0471035824917414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29194742307721105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5991036400462204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.51050525822813, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5564668156210186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5508428177794933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.716569057553956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1985329549766597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27761506745335696, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3707139232206294, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.443811294764638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.412171472389392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.34849625874531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02159124232495497, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6437948570439926, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06717195105299514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4105517703714692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.73314400899565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2747604387525517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5835163005850732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4449393236668353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30940564539092336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9043030858080697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.045355880041167806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08790812228699785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8548133108939686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.654809245158097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8586309198747712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7457555672790848, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3176901974156304, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3890634624675398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069085509346914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04471744668442312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3108622714069893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6896461401783558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2140027996032851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8480756019085007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1838562712437044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1521470897764392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2334899082494395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24073668530322978, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8671814669164599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2223930071290896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8933179764532204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0446563310875827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1587679961123718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06605947594024913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23640052791428734, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39668972167975525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.201309661018362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.169526755191546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11052601752770758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3509099303546273, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6489469226347606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1170470634076373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41887904523645014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4532164280590445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.041675125487107, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6106622805364057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7047610955615045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6489469226347606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6594674464909263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6809039917687907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05573188666047968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9409832828907476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9837571666802786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.631138250056351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.149367111853987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.974420361157057, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9822561000564494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.681330744539884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7164002131532071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.774362852475586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7457903271306584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2569281900228053, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2944189205560748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1098775089013533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0547753415337695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9904468187668456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.973945825169291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.718219459388036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8397296316808938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.774362852475586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7919203745227299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7920622157201038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8322966867718997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6489469226347606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7343057986399375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1165939846661637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6692371344127115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0871443461199708, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1182154071738746, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.185950457276126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5020958861540161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1260555858089103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0208820097773192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07459717766654679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.807357261818037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2944189205560748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.504723343143918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.68658835456588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222063000308111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1445631308325694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.631138250056351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4026420464022413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7450667439519187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.07437539370959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.311961199895645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.681330744539884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8606845007089112, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0900854740305492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.774362852475586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7457903271306584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2569281900228053, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1012509726469544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3447094429433397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3512446290671972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.426803435309233, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.598582460547678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5923728803201, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05575362456897576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6740146728823714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.968691407061372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.034848268578676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2826711750172073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7450667439519187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.07437539370959, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.311961199895645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7452802583313025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1954550494454586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6594792090959423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.954481206074125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9551861806461401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6323388098157956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.739715390167192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0089027422227317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6887764603371668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0332008459176631, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1804712504487367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4063230816422392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32176926751264107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2420733891762192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3810874733201237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29480652123663914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.536546902982735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5147375653752566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1481817273618189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030005946965775257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7888313004918248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7738494025331142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21367757149234184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0038396955478508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2695455536648008, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5110694308327228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7111794985184089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.089974336422095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5890914817610965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6866732008253054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6858981875260846, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2398276093967564, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31177613625289524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11863041685343534, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03345899172033173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5312899647641027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8112471115766873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5077139411762102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4604699256853795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4063230816422392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2418633423977662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29179376042669775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3633415074176233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030005946965775257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.773037176963556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4355893160062607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6435925024963652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4842720689189817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4227392323780446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3767028948443769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6947665695580437, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2637739031050976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32176926751264107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.536382937671526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3810874733201237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29480652123663914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2418633423977662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5147375653752566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7550103398378327, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3633415074176233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7062704808136682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030005946965775257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7235685118810677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5071051544255694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4355893160062607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06652651105161378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.248132633613423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28028038714596426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.149742220900805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9420054374304987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.610326432164864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8346491827128085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7594595921946766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29198664592410434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5529345520468193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6147150413480282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.008906903143908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1132452081347233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8936987579114556, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0463538152989933, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4206420007603302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4063230816422392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32176926751264107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.256071573480446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46788333155447637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29480652123663914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2418633423977662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5147375653752566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29179376042669775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3633415074176233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7062704808136682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0499385489856707, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.030005946965775257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7235685118810677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6777958238395447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4355893160062607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0038396955478508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1928775701465077, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04456706253418974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.281264217829728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3221430227123268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.591058436687097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9146966200408659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5710038948607976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766126372186322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9695186573451762, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.38038850887307635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0325384542136329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7339005336093872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22077988517143754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2639209364876852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5270878304645714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.328192533687126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1856073770157805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2174219703912816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.708486179944019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5940647926028096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3992460771596429, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1903167482995443, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8254037806910399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1464412006568026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7022253482154222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.859635098471592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12798153641244503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9852741867443302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2673625241176587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4801550039407732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19336534253735083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27845711224184716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2165861746408366, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.131572069060694, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4042131222767332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6284703561268519, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9259014035557966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3238414245664785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4667249043639468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4609307737911782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0914656689993076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3357860381329294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5173009889729232, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3863288833718013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9797079644150744, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6379386430396468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08256327598793656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.806212455424389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.305999473118773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9823015149736791, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2553535389762516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8350434524064388, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26993616740930837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.653770162348131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08508128560317872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4839630831171247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35293251273895776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3628323056987249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3932434303601133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4606727730505754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0692903965679843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19436046619123576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556653731019374, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03478336732445819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7782688291009212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12241193746387191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1332888688037711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47241891643702477, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5726058957271813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38756772040167153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2410478666613716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.048430937151967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.232888845636119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6331558251967105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40336826823214633, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2321420396728588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.288128346687842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7244813279708899, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5911286765437329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6185041603811976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45472863573096917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.840892719725137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3949705884248425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8682390416303027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.543089358057171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7708971161677121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9290302584781822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5820652701196818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.786824977206704, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3883500077119979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11035798386143823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.415775480105606, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.300511713153264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.99550109586988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4034365997763759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26630968194247706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21531488444143665, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8357259600318593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1087705116603561, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.056259763134513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2905305558704957, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34966099384141636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6753075411215815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48657459629571304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7776159020756273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.69749481845024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4488173969890607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29477237896513897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2994561408628891, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6964070859971225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3643819629243512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29504286384837697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2575310868869174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4720849038772585, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9936338227612247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8826337135171411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3970519549612335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4987830156626212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06671545332522777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7325571679155786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3174874490870725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45220546408854845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7316061566277225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.199231384524973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23779092219130787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2801262986619597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239030921893544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.471399665991216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3367019518459102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1745096896608778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06865665381821207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33050107583497085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2278393431620787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9709354100597369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39303436297527305, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3463623724348222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030792287910082816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.20888691327138298, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6779191444144659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.657947453816717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7555599520536183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6061978547686724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14970276153861464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5785226522640202, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1289980355264566, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1225661341756892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14433575544344995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6891123310804514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38803703270071843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07736497691788058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4673857240844015, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07932593593655732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5674615824985936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7254365120750803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7646847784776438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1284066018001464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3734899123932942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.042874478591637726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3068331710648424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.000649939118871623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3113264804136664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.646920437174073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5178289731228468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9440649182492056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5416412549378418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1288684637703326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32580025536380514, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7714482380949594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26343447628798144, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.715225334470894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1284066018001464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40690911077275027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3734899123932942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.006458624016429604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0410053210987464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.051179329926127504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.63071802574717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2377501201094003, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2954699635486718, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.639102260013698, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5416412549378418, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3410702043327873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9563733137865411, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4185071980859508, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7727827335585613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09899036021392904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.900350918147926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6467905438237753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13781263229411772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8723639563023843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40136107931014386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4183770386631287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.569924663111653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1770702575498943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1336833835563707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.191483942218624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4396904692460237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2186361320101673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9592230647753709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.900350918147926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1858706645871322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4400739828569703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.005205184280478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5674499260492071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3224409637705646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8698904081020412, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48584764589599616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9300012100191988, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8571270129547702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6467905438237753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13781263229411772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7228673758924615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.000302383733271, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.569924663111653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1770702575498943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0727593665030373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23491833976019258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.191483942218624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4396904692460237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2186361320101673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8429251873784147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4244742229665395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2546024312070766, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6467905438237753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13781263229411772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.0415185591934915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7703393738315594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1770702575498943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5716855282822604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.191483942218624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4396904692460237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2186361320101673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8429251873784147, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9570884079410513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5839553703274826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07038248535460756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6467905438237753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4817731145812987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.0415185591934915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.569924663111653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21288355433837736, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.191483942218624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09899036021392904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.900350918147926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16143880228902918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1722169257827934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4454473454551837, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4204916936493802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9002334737540703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.139005591092941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42617492477385277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0869322457650836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09899036021392904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4329736652323586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7840941438220638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7129370847650838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2810874787002974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.302243178471963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.807838161286913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4340739802446483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45112506794289076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4466605158899044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19210208719570088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0869322457650836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0597834290528496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48135015637428014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11898987295417306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4660181548207545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4496203577675239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7840941438220638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215623273168081, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1512732690057015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.136924232222401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34878119230357074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3820863180355376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9216628981842501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9109382283780112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6117330228411895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6255474560436053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.865786219264933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21671341514915998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4123746737490819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3709911771433766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2679788899880204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8775113378713097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2922524604946921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5260254267093987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.549696156545102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.019615560557028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2251675409180824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4387004093766732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.622569732796845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1921555469729836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9216628981842501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0142374753511358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8583078099530658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.136924232222401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0960704790170146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7728440562467762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.807364781028176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3442247808606473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9216628981842501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9109382283780112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6117330228411895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32334317696583503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1343389351474515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9253936154996182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4044014308798747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.031229206356047368, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5328833608330197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -7.136924232222401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2042780825827728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3820863180355376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9216628981842501, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3008825618988245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6117330228411895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3015079591262857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -8, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2262997288546647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3261847534890093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.817674388013582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8397518975207734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.527584914271778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0904935076943783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4989432920659234, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2192923404187135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4167995837200338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8910763688056536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6490489510181567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4054099899702449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4026515120534522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39015295625299246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6466348034399223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8522395464772534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11543717306011093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0458084619513595, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5005826148061729, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0845575148582889, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2789678616405902, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5681910464248483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07502806300362246, enabled: true}
species:
  - id: 106
    best_fitness: 10
    last_improved: 90
    created: 66
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912]
    representative:
      id: 9802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6059788754764921, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.73085560613047, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5739246050903128, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3183969268522553, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1896006324577382, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4853344077868105, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4650335167783421, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5167044172284014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9457086714634422, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6938339744711435, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25011540618000105, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5038313903168055, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.4299886967749349, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2763705229291846, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5866981655510315, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.85772832742951, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9642380009675808, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.790956244345895, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.39985837514362266, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.37654095901715623, enabled: true}
  - id: 120
    best_fitness: 8.751348817032994
    last_improved: 87
    created: 74
    members: [9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921]
    representative:
      id: 9809
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3971413027526443, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6672631117542753, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.005625628222001855, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1023598782384787, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.043359223416603976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3047334003703831, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.22735618306767374, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.45641518153123384, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.7616498986889004, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.619350971790244, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7944214110683732, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2243440233230296, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.03508070984163303, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7843606785921622, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2519572461567834, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9681848464078364, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8024414876603381, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9992020151288692, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.331364931917003, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.04072441700871865, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 92
    created: 75
    members: [9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9999]
    representative:
      id: 9825
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5238410957555367, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.04584691339115432, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1884595894305852, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9927461165581738, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3751925193955494, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.21904454692101, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6122267485946422, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6311572271258443, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.797480780407726, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.443488026657109, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.27976562412191874, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0867242272437123, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3627835933455674, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2152331571284896, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2071734676491148, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5689916468055396, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.619438610485712, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8745717014895693, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2940573902878279, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.006746634016754252, enabled: true}
  - id: 128
    best_fitness: 10
    last_improved: 90
    created: 80
    members: [9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.07306080531979897, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.7263349640185055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4790532871775501, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.48904284737372594, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9659740311251643, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.571685283753075, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.181771190337729, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4731887818683378, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.757921783205271, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.4240678884631577, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.039845957441694, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.067403317892357, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6803442259769907, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9386229302577838, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.070601158353703, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.2692823429132085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9221671986789508, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.9436293331644103, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8914090862416784, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9505393259804172, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 86
    created: 82
    members: [9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5186508346358785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9802159218024912, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.681686016524013, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.507397251042843, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.775716296297556, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.29480652123663914, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4692294176314233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5147375653752566, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.29179376042669775, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3633415074176233, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.044875706933544, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.030005946965775257, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4884253401239511, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.24706373040114338, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.21131211641923683, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.8814421536529877, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1431220861468063, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.022247426268195, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980]
    representative:
      id: 9858
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.09028800441257534, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6153139517007693, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7206697045744865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.605652577542858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9110943429577125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08358881542011343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.40663159067783505, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.18981658394988465, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.605939631274209, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.2887733035437705, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7254901890551732, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4361950449257752, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.18690596288225514, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8398781317298556, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.4251864179549671, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.08977658549151057, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.10431492251785363, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.299747151727797, enabled: true}
  - id: 139
    best_fitness: 8.375803246125079
    last_improved: 90
    created: 87
    members: [9981, 9982, 9983]
    representative:
      id: 9868
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7646847784776438, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9291748203067592, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.04971079176214494, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6830743725477315, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9623035666411837, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.0410053210987464, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.12782892189213718, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0475489111283571, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.987659502905984, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.09052408292490122, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3878528764423852, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7071710110485757, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.034276219763409, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0669357145789904, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.443129825183413, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9299449377876217, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9020504369030113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6241500623279261, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0825675880460683, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.20828435289107203, enabled: true}
  - id: 154
    best_fitness: 6.657897826308523
    last_improved: 98
    created: 96
    members: [9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991]
    representative:
      id: 9886
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9084941213245662, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.054274533766151045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2636909102972784, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5509134556795261, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.45377668995796205, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.133028046972101, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.569924663111653, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.771180952472772, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.341887452530764, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.10324627373612726, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8032601923510396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.1702184037094665, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08819873216282259, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5362640391551516, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8429251873784147, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.900350918147926, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4279098779832542, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.0014303478770805178, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.271750753509296, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6863530930851034, enabled: true}
  - id: 156
    best_fitness: 7.7555919449375725
    last_improved: 97
    created: 96
    members: [9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9892
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1512732690057015, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -7.201894317529997, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.4671826870216114, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.056256287921134, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.1767059808006355, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.061210309403967, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.36249591079710664, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21538253661043516, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3399053637487457, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3820863180355376, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.344896979030436, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9688858104006747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3021402413367427, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.786505643369793, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7463019981829833, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37411387499615745, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0828279073017038, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.961713126745065, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1275795624551053, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.24939621804899637, enabled: true}
champion:
  fitness: 10
  generation: 7
  genome:
    id: 722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8297403423844871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9665091640150638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2379826944755241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2656674863185833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7621133862948095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12906972634395242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06410571569341247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1144096019567746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0278869256299477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7589333566792803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0230549249729264, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9141990862099574, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1349745924491479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.649532163399241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.020063464885867188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.26373592496823317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3780238238126022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9375630327124391, enabled: true}
history:
  - [0, 0.7507374213490948, 0.014272497491312201, 0.09105949775092861, 0, 34, 4, 6, 20, 0]
  - [1, 8.286470955318672, 0.10918787929088337, 0.831464348837605, 0, 148, 6, 6, 20, 0]
  - [2, 8.501776784332543, 0.24638686045584893, 1.2205498826169614, 0, 279, 3, 6, 20, 0]
  - [3, 9.959517368527543, 0.364752522742029, 1.3934108553044244, 0, 395, 4, 6, 20, 0]
  - [4, 9.972238507814573, 0.493065465630721, 1.5661356667124269, 0, 442, 5, 6, 20, 0]
  - [5, 9.972238507814573, 0.8579538484282504, 2.0150042000413584, 0, 541, 4, 6, 20, 0]
  - [6, 9.972238507814573, 1.0278795487142962, 2.1855778682709186, 0, 600, 5, 6, 20, 0]
  - [7, 10, 1.5742581911713618, 2.6343066611098696, 0, 722, 5, 6, 20, 0]
  - [8, 10, 1.2466197543956816, 2.31019393721842, 0, 800, 7, 6, 20, 0]
  - [9, 10, 1.8402101823848165, 2.9116421421350442, 0, 914, 9, 6, 20, 0]
  - [10, 10, 1.4560451337011062, 2.4085622853800412, 0, 1000, 10, 6, 20, 0]
  - [11, 10, 2.003499574559584, 2.786317006570406, 0, 1100, 8, 6, 20, 0]
  - [12, 10, 1.738974140407, 2.591042564208369, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 1.989689992117897, 2.9396686790956332, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.7523356310587215, 2.7056663966504213, 0, 1400, 10, 6, 20, 0]
  - [15, 10, 2.0896227418416937, 2.8017581253113906, 0, 1500, 9, 6, 20, 0]
  - [16, 10, 2.334176193489615, 3.129915414671201, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 2.233300976952202, 3.0791138930232598, 0, 1700, 11, 6, 20, 0]
  - [18, 10, 2.230037925094888, 3.11791348517513, 0, 1800, 9, 6, 20, 0]
  - [19, 10, 2.480018746105121, 3.1488721857755384, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 2.1741504182933173, 3.273174407395752, 0, 2000, 9, 6, 20, 0]
  - [21, 10, 2.2375686906287426, 3.229715371359314, 0, 2100, 10, 6, 20, 0]
  - [22, 10, 2.2837558920264005, 3.1664938437631545, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 2.4645766980090853, 3.3677868996831406, 0, 2300, 8, 6, 20, 0]
  - [24, 10, 2.3152804934316586, 3.2519090274704374, 0, 2400, 10, 6, 20, 0]
  - [25, 10, 2.34269947595635, 3.282389790611203, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 2.6100215388802064, 3.4606604730076493, 0, 2600, 6, 6, 20, 0]
  - [27, 10, 2.8245502411137835, 3.5873967986093636, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.827216916750408, 2.853384647794653, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.401372782515574, 3.157089637319215, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.7309790075764342, 2.7618637297847393, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 2.193284341202661, 3.093174529353988, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 1.824572984248584, 2.931256836123364, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 2.1459760037306848, 2.983921857384442, 0, 3300, 11, 6, 20, 0]
  - [34, 10, 2.372238175988065, 3.289998814652468, 0, 3400, 10, 6, 20, 0]
  - [35, 10, 2.4470287130304924, 3.406308099143895, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.4144518116865914, 3.3861554226258357, 0, 3600, 9, 6, 20, 0]
  - [37, 10, 2.2354209318296934, 3.2159429042209062, 0, 3700, 10, 6, 20, 0]
  - [38, 10, 1.8047552558166484, 3.076449034335907, 0, 3800, 8, 6, 20.01, 0.01]
  - [39, 10, 1.6549359903531664, 2.5226612656734444, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 1.8704528474093487, 2.927795978901891, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.509725882844145, 2.5925724196052613, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.8448734780238834, 2.5599371241204856, 0, 4200, 5, 6, 20, 0]
  - [43, 10, 2.002190426302273, 2.6609513103818645, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.6769331028289216, 2.643257380411515, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.44701263040054, 2.7070590501661433, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.3468126330167878, 3.2195791795369737, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 2.0499937107240847, 2.9335316960673468, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 2.4373311285668673, 3.1597988800745678, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.191921449283589, 3.232206603157921, 0, 4900, 7, 6, 20, 0]
  - [50, 10, 1.6689180774575423, 2.453925998120956, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 2.2764353291295314, 2.8314597559398047, 0, 5100, 5, 6, 20, 0]
  - [52, 10, 1.8683445239010066, 2.9321965607995075, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.650950182423836, 2.6413468561989375, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.785733686091443, 2.8228603705299853, 0, 5400, 8, 6, 20, 0]
  - [55, 10, 2.0358494131975875, 2.9964356698634003, 0, 5500, 10, 6, 20, 0]
  - [56, 10, 2.4730990773667, 3.0457621947384004, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.168263079500741, 2.9115352879675016, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 2.321132383885548, 3.029672882902169, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 1.8549332291436813, 2.7141206264861126, 0, 5900, 8, 6, 20, 0]
  - [60, 10, 2.240957846855866, 3.102135326146563, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.197452148225476, 2.9834951647536134, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 2.0264587870253066, 3.072606363412969, 0, 6200, 10, 6, 20, 0]
  - [63, 10, 2.3649698233382375, 3.137467614731892, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 2.131845428812806, 3.0968281937400253, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.160454421732534, 2.9201727218659244, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.897673866266732, 2.9292605320873117, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 1.80018282701647, 2.6037753830661385, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 2.1009141903506348, 3.172793909483112, 0, 6800, 9, 6, 20, 0]
  - [69, 10, 2.1513148153600916, 3.076137298640082, 0, 6900, 10, 6, 20, 0]
  - [70, 10, 1.8782175133846295, 2.6734466680302784, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.949455357241332, 2.9654818053260827, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.0181385445771385, 2.8301019286911373, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 2.4248618963799986, 3.261793905257983, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.189931695756801, 2.9924886147985506, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 2.034229855929752, 2.8645304649760637, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 2.4776943383466175, 3.0327160397863557, 0, 7600, 11, 6, 20, 0]
  - [77, 10, 2.61480185903329, 3.035113200934074, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 2.0625156890777756, 2.8912461981427033, 0, 7800, 13, 6, 20, 0]
  - [79, 10, 1.8927785639265744, 2.8875390011983058, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 2.1198677444386385, 3.1436342571524856, 0, 8000, 10, 6, 20.01, 0.01]
  - [81, 10, 2.720377841169643, 3.2236606797816236, 0, 8100, 10, 6, 20.01, 0.01]
  - [82, 10, 2.10323658873344, 3.0204807778036287, 0, 8200, 11, 6, 20.04, 0.04]
  - [83, 10, 1.841758261136147, 2.7956087896398074, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.25653271379109, 2.9025249029525746, 0, 8400, 12, 6, 20, 0]
  - [85, 10, 2.1050151631975984, 2.898490969264953, 0, 8500, 11, 6, 20, 0]
  - [86, 10, 2.2883731722735554, 3.01095306980879, 0, 8627, 11, 6, 20, 0]
  - [87, 10, 2.2016718268539215, 3.013894510691287, 0, 8727, 11, 6, 20, 0]
  - [88, 10, 2.371087443055218, 3.02422270199753, 0, 8807, 11, 6, 20, 0]
  - [89, 10, 2.159653961252602, 2.945718444684952, 0, 8913, 11, 6, 20, 0]
  - [90, 10, 1.9840474541023878, 2.963844382055957, 0, 9001, 12, 6, 20, 0]
  - [91, 10, 2.3286355035765727, 3.0042691801860393, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 2.29859669579985, 3.0790507283042126, 0, 9200, 11, 6, 20, 0]
  - [93, 10, 1.8403643950432422, 2.9957979597015227, 0, 9300, 10, 6, 20, 0]
  - [94, 10, 2.432096694514282, 3.2155289388675192, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 2.795887209117599, 3.2561547518574914, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.1414856160290228, 3.0483194523691894, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 2.4121745352526376, 3.1303386090552574, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 2.0027060847424565, 3.1660605241424817, 0, 9800, 11, 6, 20, 0]
# checksum fnv1a64 8b2075a212782042
