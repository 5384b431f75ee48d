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
  target_species: 5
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

rng: 10096493935997047180 3228993896318782226 7854671647228405038 12737225163081028807 4353653497388076646 16873852516924099288 849830929232182367 15709047306997846175 9710162325709103503 11873758059034870421 6561679976346505378 17377726834895267667 867514648501269794 8072611561090410877 6045588652269113403 11719409001798414399 10934341275779164199 10323394985666536204 14439175405923001446 14116319208104798437 16761636928571536506 1967614519311451091 757699283796209442 8891336739895871078 13692559317458595510 14960409740622385747 8743444881173736129 9488538151997640796 3002895624077480272 8561242552010575078 5887455502855364048 3355472699173011315 1114561211379383391 14821176885208161293 5461355161594236220 13613704482986953737 7039628162176088480 1424768029979464921 2869346564886096167 2031764222610328824 374888991706832152 6945014944687538258 10887044861348222782 5610175168378923507 3420370523590396058 5922280992684012248 4946926555056763652 12639121799914813440 9621715496405840653 14846363020605508974 5450422899404121158 13883146105672503679 18166916102143383618 1664630519399015804 15519014749611449310 12516404381382859787 17321196516840729955 5657344347899788154 2398278864425657505 13678998117491088126 12985841753667023745 13131923933568086385 18289807259564550572 16357406142385041716 18098271254341697302 16273779198860054149 18116627147069262385 17520319147504762749 17675500217189443539 14222680957609809206 822235768264289701 7495346084973009240 5889556034661457991 13623091465625732917 3347401957098256807 6663055890266907093 5821291956345747538 15872349128043782406 17231301570326091933 14645555172691241937 18383906713104107283 11049335861966197424 17974385067701926262 5302352202895795073 1888086231251960086 17681438557977724499 14571780537087475138 17512969286100141544 4481302395137535011 14232901461627675865 13947688602252935706 12705575741072377072 15416314154425201860 16013000137825263938 14567236326672700471 8088734350169104368 971638608159557471 10745172679461602095 3237246687770336507 12415871924771105826 13822327659741457347 4009969306063329762 1748253177692175239 6871832532576525455 1826538584281526928 10273657313303669740 14824671585514780617 4086150300840037312 14951708182705084440 16614763914469493931 10816403726479169855 11511164317329669684 1037687784930063529 6731490286647833514 13615586857182392498 1099584709243299764 17758580749652681849 8555554465083741599 1476527723454714352 11472540300567532339 17794194968088233720 4137250760442417683 2396332912452725936 15361654371975550596 1009718323558671510 6036057875360118776 9646414851170008878 12938729665119351754 16859375471281441466 3991654710956976851 4681059603306192193 13222835317128139704 9074357821686847349 10018568093523037670 6162296143517402937 638294097775785864 9770834109648224751 6953432275773090865 13201917711064591426 15531182577770181994 15182414273006504476 4249773186089136623 2725833051242781668 3425872389592345384 7951257249362427351 6106325432457519226 2556414659715812965 10371216998078786659 455477045764365565 11560038802183796687 13881259346285050633 9021140020377628978 1231434636749280344 14912696860336715999 215044441208319445 17689383570944407608 1330587478445843401 13873841544069606126 13778634696091930607 13356127717172757199 4734529735686723604 10844183374027727502 9848006457801266507 171582414254342974 12507953370559307375 5471394679050258929 169127932710221316 5160138033482503940 10889540849615253009 18414320283810075221 12834278212764431209 2261968933759892673 11533542135490563828 17516680810709981204 11594100684259917189 10275252591618671718 584563600422461624 7604319432428171224 13323017638441944912 17236708341799569466 5009716742579727928 7441117469495917843 6251211836018405601 18046179634955090405 13405223346286823457 10788319151701757744 3056054501082665191 13281692472817576854 12294111418112490446 15544346598818379679 7182321694993923470 6602733452036446791 6379911576786310635 7240733773922221377 8020988608269845297 3479397167899648502 9206377041702987677 13565943328573930663 2258394564958037164 16270308636148642690 10395415562108101683 61821520434029358 9518267659051155917 4641582624201075983 17326903002827092833 9367376775115329272 465204762914701656 13973807725532339934 11836159071002693459 6218190237879614025 12901368873262085827 10155548205023485155 10894745579171396907 10507922865485224008 5900526288509203657 2174242104932593619 6747986706215156479 4223705274768610839 7646479631028685 752298168428449179 10497334420302573441 6801028050709890871 6946024000455811743 12961336190642767198 4431656455214159159 12690057611688774524 1289885372970270967 10233851616356507559 11465365971685507699 4188752597937167226 17843631881229442370 5034658328136531375 17254390139815809702 6734628857560168810 13722904230220795401 13492670626254312545 12454912117979968581 14854311782438890128 15834754642068496737 4949451474311300407 3661150742823136777 439044034185869908 11013349489169345515 10178097160725949852 724084806865070369 10619485281513932680 59118904358234724 8870651972415324657 12416564715238620114 9652595233900982622 3378377116125732436 16580205221695330847 13300405628048745534 5593148874796961914 5183022403357347044 17067877425663257371 4931832948441859203 2865793039774146450 5766718737909177506 9989878665766586278 7501111081686094383 18350137106744365284 5423027978180597249 14732140899321357270 122170143601703372 6547349307559281317 917640720332602542 17797795948087750842 8549195044888210866 11301248088334719309 8855894872498997250 10908415202783827564 5609830931703340595 5737019780795695793 1235515337542156654 17006068675747273639 1532613018159764176 4462700368727520558 3243173617918264872 5122493624116685007 1874781289225764750 3987392657418140603 12793993023048742842 14844286856934472993 11498605216753373576 7041873695828892125 14795568857678782564 693121286341198216 17367673777965749867 11947234932259420076 3974761008865476068 1008323929007981200 12480342697543380562 18300348344961671025 16405767811904945556 462933936021314311 13032698430927398821 5516264262144360528 15103438333310678795 2810382317930190598 10659034902267505002 12519433861254378772 11443201776704507579 991552602273429889 8065467705793476184 12778606270841421010 12652890878160866390 17174854949189849027 4462120917027880513 7715523761808969147 11966451323955834333 16861963894317060350 139
next_genome_id: 10100
next_species_id: 140
threshold: 9.900000000000004
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 7, 21], [10, 8, 23], [11, 8, 25]]
  splits: [[0, 8, 10], [2, 8, 11], [3, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6288413369724344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4432307126174456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.290157107528842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5900280495364179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4212940782154914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1617555675474682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.111072578916586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.220549471379908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8092443464539643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8001340804117676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.685509595371931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4732536543145986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.186336018878014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8305615462453393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0652878604707285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.220549471379908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.071409197576468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8001340804117676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2176356426018646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.87490523486911, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4696437240300475, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.372561556914204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3166483254050022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0652878604707285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2640680336067085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6172241794314184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6133101008164318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3369051839985406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8372960564102678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.320240575821633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7979708295379566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.693478171064469, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543041196663369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9412380229758215, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1998847375798931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0198423446503746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2502015114210785, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.955556618472797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8167535776526932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.5132751647989595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.436899277908081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4308041955325772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6652166933567232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7371611542084756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.282374581309769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.018211409205903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7089360401192002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44743175229582083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.168463924962875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.38839696588911, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6767465121952723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5962181935778659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3519035163076816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4245522965989674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5925242832982829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0955764199643023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.955556618472797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8167535776526932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.5132751647989595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.436899277908081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3707821875892111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6652166933567232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1716745738723371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.282374581309769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.018211409205903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.728325592118712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780911777993336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.168463924962875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2445207589901347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.218853752767039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5962181935778659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43327338947021654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5346523154339342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5392890920655792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0955764199643023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.642196134382784, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9048768699212506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8617991622923911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.5132751647989595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.220549471379908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28138688951847746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4095502210399526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7371611542084756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.018211409205903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4246637877984174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1390759097468856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4732536543145986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5962181935778659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4245522965989674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5308238810643875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1186150691493055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.220549471379908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6172241794314184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3715000331345646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8372960564102678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5078712022980636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9718890177318567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32865210879816414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0198423446503746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.664599919407253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6288413369724344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8704095679751818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3184911947434046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3433449117773912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.290157107528842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8837105892760861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6270635472986644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7828513088247004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4976300155670998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.955556618472797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0879978171204725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.20519977426841, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.436899277908081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28138688951847746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15468147715957048, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7295505246662234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7923273902156183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7172622560148176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.728325592118712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780911777993336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.168463924962875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2445207589901347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6767465121952723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5962181935778659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3519035163076816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4245522965989674, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4758968408514492, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0955764199643023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6823258982234384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9289406118798891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0098727801900895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2713538730219525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.290157107528842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38091808099008667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0652878604707285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6096757150765811, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.79752262180501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6288413369724344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4432307126174456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.290157107528842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3550790735463039, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9592936734043587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2145207466167376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7170951130029186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5900280495364179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.955556618472797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4896331030814869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.479061482562526, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.436899277908081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2260384042675867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6652166933567232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7371611542084756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.282374581309769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.018211409205903, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.728325592118712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3780911777993336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.168463924962875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32065747520164184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3318652576211671, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8517466086540992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3519035163076816, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7336867512403296, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5925242832982829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0955764199643023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9348131419747554, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6293666503821148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6172241794314184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37144931258692926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43588595199954194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.638848433255121, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.543041196663369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04704952718735689, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6338410659406729, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8091257686552025, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48016266920412165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3589714713914884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19674901584997254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.290157107528842, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5900280495364179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0810592276442792, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.7461856262560005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.263594366034938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4846547034099764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6288413369724344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4432307126174456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.738543316276688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1478527537033463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2002397223465406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4523696802385224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5900280495364179, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25145884430237775, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45998218208386865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.5132751647989595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.436899277908081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6652166933567232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.027347933847046202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2299237888747094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.816999883848671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24443196291357805, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8340351649364413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4704609871774514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5473708032671578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5925242832982829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5261697698542962, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6288413369724344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23022951516609047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.46072594657311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.052970054114939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6997576515831065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4732536543145986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7997935285498163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6702605120794864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0652878604707285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7051216861118548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.220549471379908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.897258318876914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6934299449020385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8518458179480024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8835740736044113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.685509595371931, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6919669851814714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8515557828394081, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5515923262485205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4732536543145986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.03567048621764986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7259962015064038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5367909463560738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0077387595410499, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5094907629453809, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5109521228546812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3899905562709314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.595434799572188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8458813389718796, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.596193776409065, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5214667747639694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22527180788394352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4544285705271456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25813524340888566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18120690628707525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.895758960716367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3899905562709314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22777200560712224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6929315630515013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5864300453156186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8068779080542453, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8458813389718796, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5644176109585484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.585349158833872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489348335484641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.894237967163722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3854824015661984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.466553900378864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4102293457572104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8658300064749511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5818306786148142, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7651713175305429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8521082260105092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9384693501344812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178835272436642, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4574319481945452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7542560592487613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.010051109105035927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.054419764330499554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17990101271425593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7697068011490471, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2866253222303001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6014098255651179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9878143395925738, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5192123617535486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2278208172713863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8877718274226916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2197804738844535, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.658393348425248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.595434799572188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8458813389718796, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.176067149638251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6216894012928119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6991730937492573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8339871698487573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5762741900712132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.434477221267234, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5109521228546812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0358212061827947, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.595434799572188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4986278623330491, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.185127981871386, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5921338323761268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5109521228546812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3899905562709314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8761415186206283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1003977223284598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.773886340222703, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8458813389718796, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5359143990078956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5460826974913031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9156830262850464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1436487613745958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489348335484641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.025840138509637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5986467277487375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16431729542146437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9955563904456969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0415314649190424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7192325388417045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8810903985335812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7825246535548163, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.28180031077719, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9384693501344812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16015343294606788, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2053741185885631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9666952628851206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12007495991958428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.585349158833872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.415622397169013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5109521228546812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0415314649190424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8658300064749511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8810903985335812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7651713175305429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9384693501344812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8458813389718796, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.026582920385546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.585349158833872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2650134866314067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5635171986904877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5986467277487375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3854824015661984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13543961234853086, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0415314649190424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8658300064749511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.922535120677721, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42162217252434386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4128989497726325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9384693501344812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16015343294606788, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7958098340975477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.585349158833872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489348335484641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.351813143965358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5986467277487375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.006912099215066858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8400306169822634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0415314649190424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4727619540742022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8810903985335812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7651713175305429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8521082260105092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6414692684358594, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16015343294606788, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.585349158833872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489348335484641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9161969256890976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3854824015661984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.128882296895855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3899905562709314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009286665270671235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8052920716935812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8521082260105092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1498626994886518, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6117856627007918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0643507600242477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8414390150150988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.256222193810606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1038897977507007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5986467277487375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2555984700684682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0739622390452368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3290599268850547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3899905562709314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4779459507531268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8810903985335812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7651713175305429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9757566941157412, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.50255098231425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7800515989043855, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7686897432830038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37985912789441745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2292999796775603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5593735959408423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0004549786261254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5109521228546812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9122793484912748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20423253170281908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.595434799572188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8737390244880369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7878057664606273, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8773231586838357, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6114234839750672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4337425392509155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0109289068936247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8961532476764968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.489348335484641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6050596926184517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8037365969488146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.45857958351571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.39970416436334044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12122102174505506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8400306169822634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0415314649190424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8658300064749511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8810903985335812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7651713175305429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8521082260105092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2271333215544977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16015343294606788, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08906195242317694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1775834096157607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6491509396827335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3756695210926946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17400160379156482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3435525419883882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2968984914494401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5651928238332522, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8153492142347439, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4411107226901074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.681663772896984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37281254276874254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.331492954367317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6476387855941321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39748875536892836, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3188150171798425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6147537706833912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3081657617476339, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10122529993295049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.640222380256539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.622138502305734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9875708171743199, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3869207413993753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0354176332068925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6279276222077819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0264699701881914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.319730978811646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.567103191529287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7071008751671777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9787685342169241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2290234066149828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1935555920326528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3461205429307865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.0997229472842855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5245368693472265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0652616731002742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7424970278367571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4324750602474747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3849132008891434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9200506264415789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4055669531399606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3806184731238607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0592484766324213, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15264563641565537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.515909827418909, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9673318246105325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.662693740839546, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.933168207530207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.6861872597807315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.567103191529287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4618094727916191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.504475692666123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5357131667629007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.011748727366885411, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7629346630933459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6279276222077819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0562940158677518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3558234032261207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1922577747557262, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8026367993179143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4611721277918392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5773608852211751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.289981954923549, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0375887310316125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.924786625630924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.089326773471143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6112435741931724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7301863068173493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15428381191596008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1986248379576128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6183283461404838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4596718929319201, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.703363812383164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25925548703255785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9223634626312752, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2958186738744537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1775834096157607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.089326773471143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.496350584715794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6470901735390004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.013094435280273653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2968984914494401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5968217701496246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2808156130095763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19146880479420458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11808943843205921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9023099208235621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33462730121755346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20501759078385362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6279276222077819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20811670502026247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3241717227015943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8797867446020708, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.986299484561222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6177149131957471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6271710855922303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1986248379576128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.001975901968983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18760683395592403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3456529466929814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8153492142347439, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.924786625630924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48811819343522167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6920706190047834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8185252500496987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.450076475473907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5349941938190357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6379674134251572, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5236653872628874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.924786625630924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.818769901892701, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5643197938695643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6034668308256668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5349941938190357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1614280103797416, enabled: true}
  - id: 10049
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21497813377547215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9233331690839635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.218996997659417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.567103191529287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1728961964568656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7301863068173493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1986248379576128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7647926594150413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2808156130095763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.12592135245637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.557998970306956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1590160648114063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10653201282222091, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.450451866928243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.567103191529287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7071008751671777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5357131667629007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7629346630933459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6429191549452805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3241717227015943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5614467234642653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15332146046201856, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27431905817959457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1775834096157607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4867238728294367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6552600003893393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3174047221894516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2968984914494401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9973185052841734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9091609627974185, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6510255022568079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9596693017011964, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20471703273098357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3593532013068113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.45874940502476447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2515714917773144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0139713121951557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21592319013169825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.81120487577352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.3129993153638275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7213098716043778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8537234135265998, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5906017045854015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5972856941288334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.924786625630924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.450076475473907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5349941938190357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8002615050030576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.132249615372376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5583064048059106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6116807286066084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6685571348620825, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8699871899760911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.645384042698521, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3922126529119974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.4554217423945595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.51173497967773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7071008751671777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5357131667629007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7629346630933459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8484964539250663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3939953319197356, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6444828669076426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3241717227015943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4556586962722754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7298956154473246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.861610198781256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.063124069871657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3123078364151328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38603146271628885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10417217718153005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1471719718861126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1343502403483368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.816243504533342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32569537749605676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.712766817829129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8533453383736926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6715774117331704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7301863068173493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5349941938190357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.240910730152867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3001110407702203, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5903571627269826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5254262922732904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8153492142347439, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7620489486682405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.567103191529287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8789134515225667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22431583233108887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5357131667629007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3284612560705569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7629346630933459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4128069806671799, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.581061070820978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8116392140387096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3241717227015943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3367752884223143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2884081125260436, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.790684268370561, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.153883058344816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23834221745511397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.885985082597341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0070882902523857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.474745220043292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.450076475473907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23567944553883025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5502284754542153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3269409919850079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6423693560735835, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34526968579672246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.055270376733474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42828261510622523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6673997869868065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43072344688100045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8223305719011803, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7301863068173493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5349941938190357, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2968984914494401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2077269742534558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5741044054885678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1418287309607078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5893493880885436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34234965376161286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7510521989303445, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6416479879630952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6078336953693205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21570420098345167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4516830710133688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5613921268408244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.924786625630924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.606037497053754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1775834096157607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8233814260553465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10460992070889656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6731030382419285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6225817974773363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5102222012579946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7675874825698314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2968984914494401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2175803821089421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8153492142347439, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3459633563709418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2180800930161637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5273806830567156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.496463436827443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0014239456407648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0031272846654873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6579266864014122, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17300515463031677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6042164804616075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1986248379576128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1584140537045167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5152974750610779, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5810403829883202, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2478873814743505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4793969614929146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.429012887810187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9123587098442791, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22911169014830723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2403689732213543, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8768808456749766, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1111810372901902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9584156567064663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.482051302812858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.492516029089272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7561643223968364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6578829684242673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7950629340248367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7608034613637682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16984422340963246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3655166201867956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16345146567788327, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7954147150423712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8173015961256789, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4916681481448935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9191269783282364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31892899510247286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.855215524811307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1775834096157607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8263144643969067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21415048312807616, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.003740268036978911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17179928683168122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6599627241578125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7301863068173493, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4896188238361554, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.1986248379576128, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0647336631668516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8116724620263003, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.177149403409538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2948256333305514, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07108452311840302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8153492142347439, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.390561783024526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13894770217466135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0239806696811207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4385658171542444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1618821132704638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8430181318264698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8401720419624494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.414625427003185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6366825824575912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7978609920526902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5383998349415584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8159570751609793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45425407728450135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0483125881638835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4385658171542444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.890542779499671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1416346433234517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5543237722005503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2751329465764507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.060360028558193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8397831783111981, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.390561783024526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4669591103026423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5443269950716376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13894770217466135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35805233698499994, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4385658171542444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7486454127771313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8430181318264698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8401720419624494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07101732542233807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2690870578033828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8350385417934167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9596766172168094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.771856592009615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.203236501954774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.571721548868228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1535412858850678, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3119860713926563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20595024923024796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.627357045400065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5149442374357012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2751329465764507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.4330320731756765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6430212243043285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.899008713513372, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.309381343377839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6536576691824079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8350385417934167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1751770469607628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9990932462395854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.203236501954774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1225098386458332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8013673585624437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20595024923024796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1790969129055668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48556115835041497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.351737070263357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2851064299019017, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.980728757079324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5724114472114938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9787179247760747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3170955010395933, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8350385417934167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6928407644861756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4974310022091077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.550584384383979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.571721548868228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.724634047994305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.312625341519419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20595024923024796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.627357045400065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3354311683867701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.49620860136303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.217361663314568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2125824321399746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9805616385971896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0629696120654881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04717445191683238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.801832605577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16151404798832197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0598002237581543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0149369980965528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.7699500543021824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6454175222855012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.145843271489138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7978609920526902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6828648154638857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14539411667322022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0483125881638835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2909698918573547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1699657249645865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5015450513431527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1790969129055668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8430181318264698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.7489837847482335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5045634261152308, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1423967377689594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2906569527769318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.217361663314568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6857680411620826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4044108188910682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9805616385971896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06795769814439617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7617598598794486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9307215927973425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9191267699025321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12101790907033236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1942676347636398, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1053197026695303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1423967377689594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2906569527769318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4044108188910682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0239806696811207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.597567093087998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9307215927973425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1618821132704638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.450109726934243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1181025691863713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9935164323261505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.082845746883601, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0182733585211032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9036529261238504, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7637297183602452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.627357045400065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5170550000664812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1087766968964552, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.475930606133233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7086980200654145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8778405437458017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9935164323261505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.203236501954774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.571721548868228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.921085469350467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16251686656016107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3939359028065652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33937828433984285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2751329465764507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2777986734810516, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.434794692671406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0996009654029177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4669591103026423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8226280884581125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13894770217466135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5193267094796226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.610294400390391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8722793664859516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6604145204280476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1618821132704638, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5335480338356459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3354311683867701, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3039378596634412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23945433150154138, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6366825824575912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.309381343377839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7978609920526902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6828648154638857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.43683096185477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14539411667322022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0483125881638835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.250494526069198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1699657249645865, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5015450513431527, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1790969129055668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40670513657353297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2751329465764507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.7489837847482335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2851064299019017, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.045871732876689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.683779788092582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6536576691824079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9518677317289574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37199961770189677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.160812595343704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0878107584079237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8013673585624437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.031230114543176063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1790969129055668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40670513657353297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8878746461444024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2851064299019017, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.768759118001072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.1332234634391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.587108244643285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9518677317289574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09039368701821593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.972933986285244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3166173052507233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9887236289146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8013673585624437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.031230114543176063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1790969129055668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40670513657353297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8878746461444024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7409837205235617, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.380648721423981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.853258786657774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2851064299019017, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.390561783024526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0996009654029177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1967009506788209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7608374307577699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13894770217466135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4974310022091077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4385658171542444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8271898963792883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.518587810505505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0804231775835773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6485649431686535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8430181318264698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.8775919587316476, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28607753749955717, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.410027292800299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2690870578033828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8350385417934167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9596766172168094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9935164323261505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.203236501954774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.571721548868228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.3188469154978124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.921085469350467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20595024923024796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2472422979999949, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2751329465764507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.730332429669202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.6430212243043285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12362809795616958, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4936666506338594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.217361663314568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.135605443553919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5796963080394852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.940702244777136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.033678742739043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35167200978388985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4432609495382243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40829264681984484, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2484330650859863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.56276113113263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3958590458319028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27413511606709234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2648712306642073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6467423056130688, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1748026152171258, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.875750620268422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.654006499255348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11350849092553705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.025063685327255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39197879516488965, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4936666506338594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.362594130706166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3958590458319028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.108986592799064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5475556144307707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.016687395770905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7998221886340042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.748446434633842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7590896758551087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9184620917799202, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.399738401601303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7437250777569115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0756103460546997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11597638375932529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.135605443553919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18810346127982802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3091413973980044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24963594922811386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4432609495382243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7804965682592129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9644307097246712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0251239571275643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.218491781117805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11597638375932529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7052549210119661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.892461682506509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9644307097246712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5218134841564819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4936666506338594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.49330808861647246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.566589702932284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3958590458319028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6273466729222191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8396806371607727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4898085559340802, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7590896758551087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16228372907394759, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4936666506338594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9416961887775651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.566589702932284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.837493290050175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6636498283256431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8396806371607727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9662277812742095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07509384075074454, enabled: true}
  - id: 10094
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5424730596499394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.513135269997871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6358369773253925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2648712306642073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7070157572738442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1964332625854706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3064741877594959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5395218144101306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3485286884816228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.39197879516488965, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9786283202701538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42748599155858924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.56276113113263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3958590458319028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10102718013866308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3299240565029071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7998221886340042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7069694674007219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.478455927848133, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7590896758551087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0251239571275643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.218491781117805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7085992994267535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11597638375932529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3345097398564016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2888635297097356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.289227600040036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06019816437211789, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9417792201599768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8443109772355151, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7746816166689076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.142605514768648, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.401323961507847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.170546235367188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.03035647648123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.935283411595911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.03944444462194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2598104886693763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5965125242908096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.760865150919183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6222483483822463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.148921896241156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26219234675381986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7454728089922042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2795464087116969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.101044157985595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.131412944519675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2535034569466565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.9419923477232848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6867441371256995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07327929217642673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2524334885952896, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.401323961507847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.170546235367188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.654826603639867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.935283411595911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4483823569858387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08559266150779293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4069526401045538, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.760865150919183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6222483483822463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.030232554265889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7035665437896373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0443075106648116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2795464087116969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.908673250377418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.131412944519675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2535034569466565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5423654237722673, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6867441371256995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23189339043988275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2524334885952896, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.401323961507847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.170546235367188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.654826603639867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.935283411595911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1865042232765504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2598104886693763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9714675702042999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.760865150919183, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9151118060579756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.030232554265889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44738110751989635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7454728089922042, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2795464087116969, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.908673250377418, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49180525800870634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2535034569466565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.156067631203613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6867441371256995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07327929217642673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2524334885952896, enabled: true}
species:
  - id: 94
    best_fitness: 10
    last_improved: 75
    created: 64
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10020, 10031, 10035, 10036, 10044, 10049, 10050, 10053, 10054, 10055, 10061, 10062, 10066, 10068, 10088, 10097, 10098, 10099]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9041061096464736, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7457658442730033, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.892596559139254, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.69556156534501, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.721048145102846, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6172241794314184, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4432307126174456, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1896752416279326, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8372960564102678, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.914100857038699, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.25967366983839446, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.693478171064469, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.543041196663369, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7409268466077332, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.13721645344520988, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8384435299674358, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7564989732362742, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.165096784691979, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0198423446503746, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2502015114210785, enabled: true}
  - id: 121
    best_fitness: 10
    last_improved: 85
    created: 85
    members: [10019, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10032, 10033]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.281334989561633, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.290822726107451, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.370295896979857, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5243231082710125, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.336104268136632, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5882117639099678, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.1865855959950864, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.1069261204076617, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1765844429001906, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1071664712205456, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.007065941829376643, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6870622818819434, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8400306169822634, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5587074327579105, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9523877241548429, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7151388307733257, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.676801077260323, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4251493011710508, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6730745127321771, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1354041992750301, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 92
    created: 92
    members: [10034, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10045, 10046, 10047, 10048, 10051, 10052, 10056, 10057, 10058, 10059, 10060, 10063, 10064, 10065, 10067]
    representative:
      id: 9941
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5151626988143425, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.625209098049045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1222208832320768, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.488135313337263, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.867342706404655, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2024525794965069, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9459382949955846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.452940216535575, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.21577591269422752, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1801049810356548, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0830059449200391, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.030406781896724633, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.814867968042362, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.45748317874069866, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6290272967030583, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8571916904265309, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.2896506991982917, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6910696802543224, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.41599850265305777, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 98
    created: 94
    members: [10071, 10075, 10077, 10078, 10087, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1423967377689594, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2906569527769318, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.217361663314568, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5838232903740366, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4044108188910682, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9805616385971896, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5325340836241179, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06795769814439617, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4595431099035974, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.753422719501994, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9307215927973425, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2531906968952606, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.46265566813122494, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9191267699025321, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7979711323342256, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3139152227882789, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.575958929089929, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8148667155635054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4037875218028941, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.35618349009833705, enabled: true}
  - id: 139
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10069, 10070, 10072, 10073, 10074, 10076, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086]
    representative:
      id: 10069
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.390561783024526, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8777773453720291, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8366548918778831, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.13894770217466135, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.6628812810988474, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6885009847823207, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.0239806696811207, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.4385658171542444, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.8431344786987593, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6103745901174862, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7576743299077962, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.1611563227774474, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1618821132704638, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4959146185292451, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8430181318264698, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.8401720419624494, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.666392667888448, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5172284071519226, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.762976538177735, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 452
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3050865669775195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.303670956871105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0768163656039706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5961561748222053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25091746115514874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.741439201389282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4861913357563878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36420491228516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9245065471400313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5427613045679176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21535571350584176, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5036469450403599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11692274944504805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13169495892977645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.020203241183173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34892002910140407, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2641765192129939, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8957780962027291, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5117740084562782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7030070965911892, enabled: true}
history:
  - [0, 0.00023206676177469696, 2.693151644219791e-06, 2.3306592733134303e-05, 0, 71, 3, 5.7, 20, 0]
  - [1, 4.024962182851503, 0.04700670999557454, 0.40257628897762554, 0, 120, 8, 6, 20, 0]
  - [2, 4.024962182851503, 0.1828750328243705, 0.595013449965297, 0, 200, 8, 6.3, 20, 0]
  - [3, 8.32894891315426, 0.3962728531979993, 1.1342320334074922, 0, 354, 5, 6.3, 20, 0]
  - [4, 10, 1.1818559694700823, 2.388339648770889, 0, 452, 5, 6.3, 20, 0]
  - [5, 10, 1.0868433713952348, 2.315307020447139, 0, 500, 4, 6, 20, 0]
  - [6, 10, 1.1040784441895266, 1.8563804318907842, 0, 600, 6, 6.3, 20, 0]
  - [7, 10, 0.8645073835352614, 1.901992360036973, 0, 700, 6, 6.6, 20, 0]
  - [8, 10, 1.4079779897748463, 2.422690302530063, 0, 800, 2, 6.3, 20, 0]
  - [9, 10, 1.2145617789233398, 2.503031121839327, 0, 900, 7, 6.6, 20, 0]
  - [10, 10, 1.1850906132314476, 2.559213603930614, 0, 1000, 5, 6.6, 20.01, 0.01]
  - [11, 10, 0.9305966697468311, 2.2057982027612106, 0, 1100, 5, 6.6, 20, 0]
  - [12, 10, 0.9952186126180596, 2.364855319512321, 0, 1200, 4, 6.3, 20, 0]
  - [13, 10, 1.0666360585896428, 2.3945994173158183, 0, 1344, 5, 6.3, 20, 0]
  - [14, 10, 1.3053593267358712, 2.7226925829526847, 0, 1400, 6, 6.6, 20, 0]
  - [15, 10, 1.416846348079836, 2.6264494921548778, 0, 1500, 4, 6.3, 20, 0]
  - [16, 10, 1.4302443251244228, 2.579477402573262, 0, 1600, 5, 6.3, 20, 0]
  - [17, 10, 1.756313558749098, 3.2003364807990127, 0, 1700, 3, 6, 20, 0]
  - [18, 10, 1.618597953961835, 3.0368296965243675, 0, 1800, 3, 5.7, 20, 0]
  - [19, 10, 1.5667690660597087, 2.9352194963781573, 0, 1900, 4, 5.4, 20, 0]
  - [20, 10, 1.676395076225948, 2.9909815356267306, 0, 2000, 5, 5.4, 20, 0]
  - [21, 10, 1.5013391710565207, 2.716444804421819, 0, 2100, 5, 5.4, 20, 0]
  - [22, 10, 1.3866097825699841, 2.6570459294757125, 0, 2200, 8, 5.7, 20, 0]
  - [23, 10, 1.5568891578973088, 2.822671172315705, 0, 2300, 4, 5.4, 20, 0]
  - [24, 10, 1.661257433425462, 2.9555696844076627, 0, 2400, 8, 5.7, 20, 0]
  - [25, 10, 1.793603088127022, 2.616904691119858, 0, 2500, 4, 5.4, 20, 0]
  - [26, 10, 1.5164128001184485, 2.7698005877226755, 0, 2600, 9, 5.7, 20, 0]
  - [27, 10, 2.2504085048167175, 3.214298288560646, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.2130568241339226, 2.418246930473587, 0, 2815, 9, 6.3, 20, 0]
  - [29, 10, 1.5988716036987327, 2.96526424211376, 0, 2900, 7, 6.6, 20, 0]
  - [30, 10, 0.8349860803709714, 2.4295104346782015, 0, 3000, 4, 6.3, 20, 0]
  - [31, 10, 1.3538435819465133, 2.4856279579468255, 0, 3100, 3, 6, 20, 0]
  - [32, 10, 0.8537832305840004, 2.1899631274205253, 0, 3200, 4, 5.7, 20, 0]
  - [33, 10, 0.9033493679950872, 1.7815774779687692, 0, 3300, 5, 5.7, 20, 0]
  - [34, 10, 0.933634103470343, 1.9951877582008475, 0, 3400, 5, 5.7, 20, 0]
  - [35, 10, 0.8792596496026115, 1.8545777835870851, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.0208052599556097, 1.9501051266241933, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.1421371142946233, 2.1280698214179727, 0, 3700, 6, 6.3, 20, 0]
  - [38, 10, 1.4304706020148519, 2.483485419926867, 0, 3800, 6, 6.6, 20, 0]
  - [39, 10, 1.889865855671573, 2.9779903181472474, 0, 3900, 6, 6.8999999999999995, 20, 0]
  - [40, 10, 2.06930576107299, 3.020433602803908, 0, 4000, 6, 7.199999999999999, 20, 0]
  - [41, 10, 2.000487083396434, 2.9349933388464997, 0, 4100, 6, 7.499999999999999, 20, 0]
  - [42, 10, 2.0357416574861165, 3.1548147855170035, 0, 4200, 6, 7.799999999999999, 20, 0]
  - [43, 10, 1.9715484116908795, 3.582769929562523, 0, 4300, 5, 7.799999999999999, 20, 0]
  - [44, 10, 1.475663480326097, 2.980824133543364, 0, 4400, 3, 7.499999999999999, 20, 0]
  - [45, 10, 0.7164037076419814, 1.9584466651063313, 0, 4500, 2, 7.199999999999999, 20, 0]
  - [46, 10, 1.1730714391789498, 2.523781207775813, 0, 4600, 3, 6.8999999999999995, 20, 0]
  - [47, 10, 1.1923316601036174, 2.521914407442704, 0, 4700, 2, 6.6, 20, 0]
  - [48, 10, 1.4197216797567251, 2.8723366894594076, 0, 4800, 2, 6.3, 20, 0]
  - [49, 10, 1.4339501702390134, 2.782025713908302, 0, 4900, 2, 6, 20, 0]
  - [50, 10, 0.9534666487829727, 2.4650531110385194, 0, 5000, 2, 5.7, 20, 0]
  - [51, 10, 1.286333208780446, 2.738527635669459, 0, 5100, 5, 5.7, 20, 0]
  - [52, 10, 0.9587861169595788, 2.4276915682641578, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.3920324642363548, 2.6393535195607636, 0, 5300, 7, 6.3, 20.01, 0.01]
  - [54, 10, 1.5060660611560872, 2.745864798850331, 0, 5400, 5, 6.3, 20, 0]
  - [55, 10, 1.34894511924455, 2.6936676075627117, 0, 5500, 4, 6, 20, 0]
  - [56, 10, 1.7515603988732908, 2.9082805894837827, 0, 5600, 9, 6.3, 20, 0]
  - [57, 10, 1.2942829685929669, 2.4237061568358182, 0, 5700, 4, 6, 20, 0]
  - [58, 10, 1.4320794504729684, 2.4896951589937695, 0, 5800, 8, 6.3, 20, 0]
  - [59, 10, 1.7765423063795487, 2.752111535466979, 0, 5900, 5, 6.3, 20, 0]
  - [60, 10, 1.3437884981202297, 2.202134194620888, 0, 6000, 9, 6.6, 20, 0]
  - [61, 10, 1.4983530964729816, 2.565055094423687, 0, 6100, 4, 6.3, 20, 0]
  - [62, 10, 1.6405141674962003, 3.058541664917162, 0, 6200, 8, 6.6, 20, 0]
  - [63, 10, 1.8608331176664925, 2.942914864550309, 0, 6300, 8, 6.8999999999999995, 20, 0]
  - [64, 10, 1.296092391434701, 2.3272691977976403, 0, 6400, 5, 6.8999999999999995, 20, 0]
  - [65, 10, 1.8235838707230014, 2.7025526959376682, 0, 6500, 5, 6.8999999999999995, 20, 0]
  - [66, 10, 2.1861935829015526, 3.301834845461472, 0, 6600, 6, 7.199999999999999, 20, 0]
  - [67, 10, 1.908982738789204, 3.0355532475567646, 0, 6700, 5, 7.199999999999999, 20, 0]
  - [68, 10, 1.7751564321979252, 2.773061699662538, 0, 6800, 4, 6.8999999999999995, 20, 0]
  - [69, 10, 2.0130387410299564, 3.172337200630133, 0, 6900, 4, 6.6, 20, 0]
  - [70, 10, 1.7959427824033571, 2.960123722343642, 0, 7000, 4, 6.3, 20, 0]
  - [71, 10, 1.804897275460749, 2.7550268274144587, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 2.1317334297758683, 3.063175045107463, 0, 7200, 6, 6.3, 20, 0]
  - [73, 10, 1.9840180193482662, 2.8911612580931774, 0, 7300, 5, 6.3, 20, 0]
  - [74, 10, 2.2395534442064955, 2.9755506066517583, 0, 7400, 5, 6.3, 20, 0]
  - [75, 10, 2.2829354494516068, 3.0877037448316185, 0, 7500, 6, 6.6, 20, 0]
  - [76, 10, 2.2331357409546744, 3.002156241206694, 0, 7600, 7, 6.8999999999999995, 20, 0]
  - [77, 10, 2.504162150930888, 3.115739982481948, 0, 7700, 9, 7.199999999999999, 20, 0]
  - [78, 10, 2.175438134475992, 2.8799835124282036, 0, 7800, 6, 7.499999999999999, 20, 0]
  - [79, 10, 1.6258010219105485, 2.4038134883777764, 0, 7900, 5, 7.499999999999999, 20, 0]
  - [80, 10, 1.7134426177639268, 2.4734166379942084, 0, 8000, 5, 7.499999999999999, 20, 0]
  - [81, 10, 1.8962389782404687, 2.763744766331467, 0, 8100, 8, 7.799999999999999, 20, 0]
  - [82, 10, 2.714199717919513, 3.466421075770554, 0, 8200, 7, 8.1, 20.01, 0.01]
  - [83, 10, 2.277586559854841, 3.0935004174280314, 0, 8300, 5, 8.1, 20, 0]
  - [84, 10, 2.1305936665144043, 2.963506749993009, 0, 8400, 4, 7.8, 20, 0]
  - [85, 10, 1.722553322022315, 2.5706024205106757, 0, 8500, 6, 8.1, 20, 0]
  - [86, 10, 2.0168635125671623, 2.892960315051137, 0, 8613, 6, 8.4, 20, 0]
  - [87, 10, 1.6490428559419401, 2.5593098905047182, 0, 8733, 11, 8.700000000000001, 20, 0]
  - [88, 10, 1.793985051606176, 2.8527363138407176, 0, 8802, 6, 9.000000000000002, 20, 0]
  - [89, 10, 1.7976614849988595, 2.8986769003385966, 0, 8900, 6, 9.300000000000002, 20, 0]
  - [90, 10, 2.2109312473162803, 2.7878148102340443, 0, 9000, 6, 9.600000000000003, 20, 0]
  - [91, 10, 1.7649237330309824, 2.4984808219968238, 0, 9100, 4, 9.300000000000002, 20, 0]
  - [92, 10, 1.8910357192874974, 2.935507960816575, 0, 9200, 5, 9.300000000000002, 20, 0]
  - [93, 10, 2.136147187889984, 3.1743597401296335, 0, 9300, 4, 9.000000000000002, 20, 0]
  - [94, 10, 1.8915197120845695, 2.885718666920431, 0, 9400, 4, 8.700000000000001, 20, 0]
  - [95, 10, 1.978776129799856, 2.8276971430364184, 0, 9500, 7, 9.000000000000002, 20, 0]
  - [96, 10, 1.3918846533866036, 2.3292520806744044, 0, 9600, 6, 9.300000000000002, 20, 0]
  - [97, 10, 1.8627235221414764, 2.823296960709179, 0, 9700, 5, 9.300000000000002, 20, 0]
  - [98, 10, 1.7353463416621968, 2.5669624224532206, 0, 9800, 6, 9.600000000000003, 20, 0]
  - [99, 10, 1.723121856086349, 2.581169541713669, 0, 9900, 6, 9.900000000000004, 20, 0]
# checksum 642cf74d77ddfe96
