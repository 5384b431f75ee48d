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

rng: 422730066612945962 11318774973439580921 8632434174291426442 7405712674022185186 3957296100317481900 5303673470675645839 15139649148418963697 5276190950469858248 16507994254449495703 6304927156004700638 9099678697487465894 12822684103809958851 12091185946829448073 13056490905881608956 11707363532772462146 2337616213880151160 3644022621580858450 12559319831433844930 5159874006038888908 14843121128326638129 2031057303963881075 9027460449671750099 3819836718232147621 13594548672395164682 4196097914079184773 3758132342914130848 13559298283139943221 10554429711370068563 13293815682724313055 8115034293240992083 13355138418626623777 7363352836337619483 10566644543010362255 2738900722463307684 17823835671094801794 16400593898441140166 14623347990535045514 9797698343394382166 10849553127451406099 7979876658853597608 16306962606222056110 14595150375616984978 12528531673213075573 14200996612313384007 7396390784579375272 1252812569671378520 15419349964518982972 64582211565203450 13666749805376777693 9959565769183669337 18266740900346108671 15391464031582612575 9215641472539351001 1934296535282597339 15701867207564529562 18005068732533709598 3059335162152547634 569035324503420604 3071988111257866191 14971469774265138055 8456781124486771680 16315341508161667697 7228392028575641264 8220973993217698118 13735254317345008308 10653038879513900112 9135029600242056256 3136916928814205409 9137423157834252255 14846675140836515414 9948596963626393506 2438223233119265447 6367484055318728005 14716468653643072754 14895505307696420569 15690971346139602794 15176673769231057969 6305594354177788825 2928238761444445974 14771190319077891294 4697569637031642984 4869875362885235253 6251307354880559307 16025003389336625470 7304150171705641327 13729826130938634232 2737644805294975572 5547956825627679905 3697957754780701296 7235599634640168617 16621232079434906362 4173690566479653548 13002295619348834126 16741131193341266011 6022405995295323870 8325430264595861166 14509059484909575438 14618269548279891111 12198697683725776865 12297321608305572239 13593740085477649031 1832443962178307074 7803660031676837197 8074287248833140715 16247332546757462692 16816908017241944325 5644696459108925364 7594125992393732730 11612603708215433740 10984307123975260530 18352649950127812650 11080434699251855377 14238010306180743161 1408009522384759459 11979739120377358558 11617654433358850768 4468582711763488140 18001229115327280949 11330166136210633427 15735406192610405249 14773825159653885078 9807177820084639400 457906396993060876 10531671771614103752 15204450602682030756 5442374238362861778 5344314845997373012 1168895229132928785 6539754453078408663 6299550037467706060 9945841619183826113 5826319384551436315 16730536814710350522 6138759537468691561 16225992217144128393 2268750900421136900 4485270327930085219 16266523513191189675 3583070578612138129 15630182005524487087 3171616952319614935 15439256033404689009 11403124906308738692 16386837825290405779 7469216561770190608 12818273004835583717 7871015169265135106 15642180403826451591 3695193351434883940 438789683226778703 16877529996631433760 15726521908608786747 14460106899726187609 9531515093749418938 12869094683113537343 6946026571965000850 4587856160737568363 11384835646209930814 7810789968843884830 3330720356582958829 6105707378296592749 15312550195027070757 11568531970843937045 7845357566104494104 11419184068580492805 9888863539348427258 4133842009513397986 11079840075768776275 4945707408342824374 6831359687223782794 3715895815208591076 11272195823157035597 18032452525623398566 7265419650921112908 10573188058342062992 4215301937693717577 7465492405945743028 6102921641295800264 2574045656183168163 7873186034452360327 10795474257055115991 9866827457909724927 14854829858367897886 3858354475084079836 205913096771584172 79420214233286421 10482783803690820218 283103047670234136 5259280167741870922 10243504173181786792 3041889794882630788 526041643527638615 4482942149624434624 12910891807176108094 15913003764453496799 13106650910363884565 9754627071353241385 13702915908713689176 161985495187682687 3247677622034587083 4731167917560069045 9674975203376608375 9293971440489100357 7501729546966082887 5428897588058155821 15015555370762280343 6424595028229812034 1853646688208984753 9831956639380969401 8673797062542406068 10949187226556527414 16501229150385733685 11033249598478548326 8881513661586622185 7120260545775265633 15595725937279599668 14583951356257800927 10039508352127023006 1946385931993073666 5976317377046670320 2759371543129481794 3623480021229528581 16673747684352454374 442355811539571815 9127535539714665563 11830202452478820421 11109554731454628045 10170016679949889918 8730358855324569269 9735938150661970974 7447140146625612807 14381778938977003165 17758393176306851056 6331799091524385885 6703212310225802580 2069367868137376202 9510701792811440694 6381938103444929086 12011410033413154172 550112887272127604 7015394659851561224 2743934628421544214 16040308183853064551 14779964921165773789 6919027544204257875 8945107058066429007 13781887821717093234 8709863134349948064 16147095587472125048 790774672678884902 11088740328009184851 8885411527313426679 9843228825937918144 7987782663506031435 4238123827686368974 10948074956298750500 384294075138482478 12924377161114898000 12677838257788100950 15641322027796689983 15428964871632722033 2603884451019779837 7229449801007234813 12327772551813326262 4939442702009794857 12359974431279389210 8391499743891038593 5153002295607308763 16020956891009675917 6061751719245232121 10978308587745390195 8147607118751190222 5598594577500026070 17588911592639495974 13125738337795545250 17081941548266952679 18234392334110653907 11652258196797907970 3168657728408817609 3117791456253196817 7842315043167198016 13161928731405165724 10528751312260628109 9379875566339669010 16771324266044829458 5310582065941617834 2491867334148806474 5962415452924207651 14561021754735944827 5291130316528486004 14901606831204172582 12131281487851154594 13475454184684466538 17267340743269221745 13303621170342003478 9352048246248334589 2192712920560894793 8708855849959497250 13306583111652568513 201291037267462514 18329691784552721247 14864240007183942822 13193749080710288185 11292604976437152544 15040085640896182942 8900693743616631662 13461282148265343658 8897392615925600428 18137555217566644994 16292315951446413042 1685269341655840117 8235466852626476679 155
next_genome_id: 10100
next_species_id: 43
threshold: 6
innovations:
  next_node: 12
  next_innovation: 21
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 7, 10], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 19], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [10, 6, 18], [11, 5, 20]]
  splits: [[0, 5, 10], [1, 5, 9], [1, 6, 7], [2, 6, 8], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5910085776208125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6312022957504471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5307891260961557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6614771896350637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06969656994475915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643699998614982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00011740944149080113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1464086243439007, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4587704577013582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5705206031755584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4508554922305843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5953224224963841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17332652042637725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.801992641145641, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.887263553414846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8193112014283935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643699998614982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1148945356570906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5866213478531431, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8659896335678677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06969656994475915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6154900204788678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0260879540926255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5052258957324277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.254835208079979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5444548557164703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8650305057099121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4886773917113705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.798675816867976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4415342064135066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4495028040525737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9030039290666014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5670427594396676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2554427972057838, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4071476483240675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1148945356570906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4951624719247683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5307891260961557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4587704577013582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4489162275034537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11046561006551925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6785103111477024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17332652042637725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.614651565525892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.846207733721965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11736990039667816, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8762330892541675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2235176190783907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1315191936057893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4468043633714245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.415811298707225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2649263184697916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3850586567503387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2928038600471332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5910085776208125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1148945356570906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6312022957504471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.452326993647993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3796054996855407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.274808380559225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9945546311655333, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4184342885841552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.434388716140463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35293099096538466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1527399554470523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.013982739991556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5371394075559853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4816113479786247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6312022957504471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025027774098162814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.163464042435273, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2222877022252836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5049210457820572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24406910511173305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7697438633117464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43197088402621897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3722700374741827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9782835948515194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.488485208569854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.156563778356066, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8022246875322357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9090021812757161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1707238660750043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.654211434635765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.516288907105735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25172725402756096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43279553651801417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16792233323609795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.91602715140177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33979220716195435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1639899191973785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4184342885841552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.846207733721965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07751550062083273, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4587704577013582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43197088402621897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3722700374741827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5038551867198394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6523452023781777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.614651565525892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2118960840866853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2000063729108601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.866510814375105, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5707491230064752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5605385026581353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.699055832154257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34604962318976695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21950321336016376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5317768571037123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.82836714062291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48078481773864346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5327286191668255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.582175522468422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37641958327211134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2816944054289057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03784617737505136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25181218553176515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8468503050415288, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8022246875322357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0846844460261229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1453286034031143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.93743186933886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13993015163843997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43279553651801417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3311430904686112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5317768571037123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.019061169641207687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9691347800695903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1132948394138564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1792664422916204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.54348657530111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8420838802429034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5009306331696814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1499640626671247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8650305057099121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39699151192722354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4468043633714245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.409345543983665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841922149273564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2508640512701796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5528165291599512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.887263553414846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.496059469201823, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4446613206802272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643699998614982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16943675184196205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.05445785813128916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2947515915022703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.774906069243114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2279111578958086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.93743186933886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13993015163843997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43279553651801417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3311430904686112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5317768571037123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3511789242864227, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33333212356631137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06969656994475915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643699998614982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20811854849114128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8821185727498542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7697438633117464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43197088402621897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8624499465914686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17332652042637725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7991456227025067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.887263553414846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5064098615640421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.442066241654627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5910085776208125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6711221080642397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.7912222764654047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4587704577013582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5705206031755584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5497326892695147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1437837349609633, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35575570582979144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24406910511173305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.012917763408768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10018802532566856, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.006122478845617341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6154900204788678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.10660476800936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18998861933175237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29237805144479195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9090021812757161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6578875082854639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.654211434635765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5354355453762845, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25172725402756096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4325129414279463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03757603989683567, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.91602715140177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9123088897270446, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9572865141357692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7912240904112484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.010986239475033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18071819698187475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34604962318976695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21950321336016376, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.846207733721965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.007780143531796568, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.032762833545240726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5399316974468356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9055467034181155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3342627686179114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.215298534269739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19017240079795533, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3430562883217039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.091216588700489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06969656994475915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4468043633714245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13993015163843997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9030039290666014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1511355792003015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.737249066804753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.71570187335194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3685906212406032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3374696325631215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17582534322518406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5433297276861584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.786774413462313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6960407660695966, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30265553976620846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8955325881955383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7862962418478252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5009306331696814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9034599187983887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.798675816867976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.659030729677622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2508640512701796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19563665400332586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6774919301800675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3301097294723365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.328594093723173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.579347911260051, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.055776837708924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06912297560135566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03917693655154064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6551255860639362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1626622441895047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8323925791063843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13993015163843997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44082186671053175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0446244506624818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.278512179174039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46074187639938347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21526708633824565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1096788715249113, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1276159181767218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9436029699174041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1148945356570906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.523998388976826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7652865010338878, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.009547170526034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8955325881955383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38026018822756186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5705206031755584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2660480346819782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6481620383073325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7150582429417636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2265441435840202, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9320762436771586, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.887263553414846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6356649520542177, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4587704577013582, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5705206031755584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4508554922305843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6084690733313123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5702618095750656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45408033880960924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.614651565525892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.887263553414846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4677001120737636, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8260094899105414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5433297276861584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.450974780882045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0831758489104284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1792664422916204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5986361603718372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7064096000859599, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.278512179174039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8022246875322357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5037251324826142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.264840208135048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9194800552102387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.93743186933886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43279553651801417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5297196908411674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.419104403836731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6818812149519566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9034599187983887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5360778452998016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3878680816572002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4456058292972118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.254835208079979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.793719919574094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3722700374741827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8672813428206823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.786717972631074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4088843835767448, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5469580330541917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9090021812757161, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2222877022252836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.582175522468422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5137808274626243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25172725402756096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1350535962317786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2586062911757367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.480483940890431, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2030492197956977, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2571607341501436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6489471087698643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06969656994475915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643699998614982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37641958327211134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21822857582903013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1328056533614559, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.275424635706877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8468503050415288, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8022246875322357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18674361629466185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9034599187983887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.219414703416366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2134062101968768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2298500057066877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346441827219474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10621108214085284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15989454927660074, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8182884449540837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6377346790660994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5528785690328883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.18986509075637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.820916012116394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4660843743543426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.007679483812121746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47831734311488316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37684796092388195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1084730365324944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6265739790148368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4745102856388271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10920583426325559, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6201735201487467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5321568635150857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8386656253958829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.516571419336293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43245713547503284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.870538552946607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4530383319320752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.156957334336768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0632358825823682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33445113831361106, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.98185783317924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07068178366358652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.582577259025143, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8224039523765363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7118511772130296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5701016201447064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.095626326338165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5101346504719526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.577992639695645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25102592934292844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2322727666475615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.748077249286448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7076385977414741, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45496716732649056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16141422234763605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.581683334907991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5021286171137731, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06478608187548424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26467321436003344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4216599110915221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.025678835377491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6974274829499068, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9458253962805756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2953622564635019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0156500372053623, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4960999856538201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5313652201676287, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5859770968861819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5067868507984357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27494130287649765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4883979099218217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40724415067841924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4660611302567066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9412899925016747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6053715808150812, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.995644590407607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48169026784347546, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4476057875570798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5361925154288323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7659966354959318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9230369836260417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.588484543499104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2604721695811505, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19858740732824653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.301211795296677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.309362173533033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40737237253584047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.989452789651028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6182927023812611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.93020253180057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3499086288134596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.021579893610941814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0748975972645383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.382676586265982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.417039708949146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24190370497081415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37468036338876826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.3979971772630755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4991817550061868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.875727313603279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09070658880173108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5688212470642546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5325488403679569, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5305284951496816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.661110956920715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7183496843930794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16786155740096398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8291661539000265, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.875652807332981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5881228373573766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6589361206156426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.1903674650126135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6320914789763363, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3205229556516667, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.836066510590171, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4535956180407805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.685731481897481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7337129952419024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7334625019148132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.1884010583788704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11429928967164901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8623126093350622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08895459935681055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48241865700353315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.1943842895819134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.034170435295438, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6876179293427993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3298247766831117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.544136049098083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06274520023580443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6844658064802593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1821439214654353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10727948320537607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08047244407168896, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.964461817458618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.325364449226653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3397907159306208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8194219130254394, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.515392891037852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.872781003410303, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.052226253869234296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.157316537692472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6225420727903064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.691578580810584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5188025648317763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8944596247373422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6626604638408335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.631643860690283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5900835595077405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5760209273534627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.534773526768819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3369737798119912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27624738399404236, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.056345511462216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.97348299915153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2864442194054851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.91042121517581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2289207964483595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.057856669278845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.29031644381033883, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6735700518645578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4955399025123403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32158287813638664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5584592929467598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2842125467450175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.143347746281965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.24330171434187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39616747411891623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3883499955288716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.979711224272509, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2631374438209586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9956831350343851, enabled: true}
species:
  - id: 0
    best_fitness: 3.4161655306373677
    last_improved: 69
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10054, 10080, 10085, 10087]
    representative:
      id: 9942
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6614771896350637, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.34258119645888624, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6239541966541116, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.582175522468422, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5205159446539405, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7516935324417152, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.08857943529387777, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.34702958683312457, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.38013745766215, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
  - id: 41
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 99
    members: [10021, 10032, 10049, 10050, 10051, 10052, 10053, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10081, 10082, 10083, 10084, 10086, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9947
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3308453955559057, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.574580571997474, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.36399167033923185, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.555410855996702, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3308356208750647, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2787320740460292, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11873965994697183, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.21967884361338197, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.740171952734366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3128482969634181, enabled: true}
  - id: 42
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005]
    representative:
      id: 10005
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5444548557164703, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8650305057099121, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4886773917113705, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.798675816867976, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4415342064135066, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3885914027231107, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4495028040525737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.9030039290666014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5670427594396676, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2554427972057838, enabled: true}
champion:
  fitness: 3.4161655306373677
  generation: 54
  genome:
    id: 5408
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5910085776208125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6312022957504471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5307891260961557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
history:
  - [0, 0.4960464868982175, 0.017447260104279997, 0.08629026101999754, 0, 79, 1, 6, 10, 0]
  - [1, 1.6898265817498626, 0.08525047584448117, 0.23420076308388962, 0, 126, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.1331966355693797, 0.2837626788432907, 0, 200, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.3454287393841279, 0.45595324541006466, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.35015988362719885, 0.4142486673346161, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.39664702236086513, 0.4343151792624775, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.40534299824558173, 0.3629957742811686, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.4865101766539775, 0.4454925029865855, 0, 700, 1, 6, 10.01, 0.01]
  - [8, 1.6898265817498626, 0.5761511992598459, 0.5279865828282846, 0, 800, 2, 6, 10, 0]
  - [9, 1.6898265817498626, 0.5436378703048363, 0.4786963381089013, 0, 900, 2, 6, 10, 0]
  - [10, 1.6898265817498626, 0.6632907480875073, 0.5055912840455135, 0, 1000, 3, 6, 10, 0]
  - [11, 1.6898265817498626, 0.7265292773069085, 0.6272174076696321, 0, 1100, 2, 6, 10.01, 0.01]
  - [12, 1.6898265817498626, 0.6108601016113288, 0.5609382584672381, 0, 1200, 3, 6, 10, 0]
  - [13, 1.6898265817498626, 0.5836312220077542, 0.4415200529688144, 0, 1300, 2, 6, 10, 0]
  - [14, 1.6898265817498626, 0.5941389169009341, 0.5056646823183002, 0, 1400, 2, 6, 10, 0]
  - [15, 1.6898265817498626, 0.5929313199648362, 0.5257606719805693, 0, 1500, 2, 6, 10.01, 0.01]
  - [16, 1.6898265817498626, 0.6956801553991419, 0.6438491092309213, 0, 1600, 2, 6, 10, 0]
  - [17, 1.6898265817498626, 0.7343809106399409, 0.6588759019941871, 0, 1700, 3, 6, 10, 0]
  - [18, 1.6898265817498626, 0.5772088956224724, 0.6315429665958929, 0, 1800, 3, 6, 10, 0]
  - [19, 1.6898265817498626, 0.7864987104758405, 0.6161047687109817, 0, 1900, 2, 6, 10.01, 0.01]
  - [20, 1.6898265817498626, 0.6132294433977514, 0.6115666802390173, 0, 2000, 2, 6, 10, 0]
  - [21, 1.6898265817498626, 0.7027597281010961, 0.6348801551015233, 0, 2100, 3, 6, 10, 0]
  - [22, 1.6898265817498626, 0.6919629212600316, 0.6322077278384508, 0, 2200, 2, 6, 10, 0]
  - [23, 1.6898265817498626, 0.7388999353475869, 0.6439534249963947, 0, 2300, 3, 6, 10, 0]
  - [24, 1.6898265817498626, 0.7408942196512541, 0.6055548912000152, 0, 2400, 3, 6, 10, 0]
  - [25, 1.6898265817498626, 0.6431962377095793, 0.6228369299727154, 0, 2500, 3, 6, 10, 0]
  - [26, 1.6898265817498626, 0.7280231656209659, 0.6625593264014968, 0, 2600, 2, 6, 10, 0]
  - [27, 1.6898265817498626, 0.7269334924860992, 0.6695757373647752, 0, 2700, 3, 6, 10.01, 0.01]
  - [28, 1.6898265817498626, 0.7938657181403995, 0.6244517561415881, 0, 2800, 3, 6, 10.39, 0.39]
  - [29, 1.6898265817498626, 0.7384713734498841, 0.5951280579640585, 0, 2900, 3, 6, 10.31, 0.26]
  - [30, 1.6898265817498626, 0.665016590671504, 0.5495436789888063, 0, 3000, 3, 6, 10.27, 0.27]
  - [31, 1.6898265817498626, 0.7534408964375819, 0.5794086499266193, 0, 3100, 3, 6, 10.37, 0.3]
  - [32, 1.6898265817498626, 0.7379700762440602, 0.5871839948075411, 0, 3200, 3, 6, 10.36, 0.31]
  - [33, 1.6898265817498626, 0.7645880461934269, 0.6270711120396714, 0, 3300, 3, 6, 10.32, 0.29]
  - [34, 1.6898265817498626, 0.6022542809712196, 0.5568373150351844, 0, 3400, 6, 6, 10.35, 0.32]
  - [35, 1.6898265817498626, 0.5340084657186555, 0.4277270758432324, 0, 3500, 5, 6, 10.24, 0.21]
  - [36, 1.6898265817498626, 0.5538637178443853, 0.501161358578715, 0, 3600, 4, 6, 10.18, 0.17]
  - [37, 1.6898265817498626, 0.6669518870609241, 0.5719773966838378, 0, 3700, 4, 6, 10.3, 0.25]
  - [38, 1.6898265817498626, 0.6612375766265317, 0.567665820295146, 0, 3800, 5, 6, 10.3, 0.22]
  - [39, 1.6898265817498626, 0.5811940597915488, 0.5072661333684898, 0, 3900, 5, 6, 10.27, 0.18]
  - [40, 1.6898265817498626, 0.6014753033605271, 0.5045022708045283, 0, 4000, 4, 6, 10.17, 0.13]
  - [41, 1.6898265817498626, 0.5867102313514102, 0.5314618365964477, 0, 4100, 5, 6, 10.27, 0.25]
  - [42, 1.6898265817498626, 0.72843575768227, 0.5673719038725321, 0, 4200, 4, 6, 10.17, 0.16]
  - [43, 1.6898265817498626, 0.7757427738154248, 0.6401022087479938, 0, 4300, 4, 6, 10.23, 0.18]
  - [44, 1.6898265817498626, 0.8064333515729666, 0.6493770093417651, 0, 4400, 4, 6, 10.25, 0.22]
  - [45, 1.6898265817498626, 0.6821787878923034, 0.6639246254396141, 0, 4500, 3, 6, 10.47, 0.34]
  - [46, 1.6898265817498626, 0.7148167090559423, 0.6255287400210562, 0, 4600, 3, 6, 10.36, 0.26]
  - [47, 1.6898265817498626, 0.7818736373176394, 0.6165188275831488, 0, 4700, 3, 6, 10.44, 0.36]
  - [48, 1.6898265817498626, 0.7512035927408555, 0.6679580898555821, 0, 4800, 3, 6, 10.33, 0.31]
  - [49, 1.6898265817498626, 0.6137295033174275, 0.6071409897208139, 0, 4900, 3, 6, 10.45, 0.44]
  - [50, 1.6898265817498626, 0.7757582038874642, 0.6352522510776747, 0, 5000, 4, 6, 10.35, 0.29]
  - [51, 1.6898265817498626, 0.6958998852599159, 0.6634522669698054, 0, 5100, 3, 6, 10.41, 0.35]
  - [52, 1.9108059633974692, 0.8529052944748847, 0.6902204466122759, 0, 5206, 3, 6, 10.29, 0.2]
  - [53, 1.9108059633974692, 0.6387490944322947, 0.5979894672756804, 0, 5300, 5, 6, 10.42, 0.3]
  - [54, 3.4161655306373677, 0.6923569841974913, 0.6718079433757457, 0, 5408, 4, 6, 10.33, 0.28]
  - [55, 3.4161655306373677, 0.6773616522933185, 0.670105594242904, 0, 5569, 3, 6, 10.28, 0.23]
  - [56, 3.4161655306373677, 0.7258589545332157, 0.6810592110198501, 0, 5666, 3, 6, 10.27, 0.24]
  - [57, 3.4161655306373677, 0.7649759615956345, 0.6555971216670008, 0, 5723, 4, 6, 10.47, 0.42]
  - [58, 3.4161655306373677, 0.729351123389299, 0.6682177234568213, 0, 5827, 3, 6, 10.23, 0.25]
  - [59, 3.4161655306373677, 0.775669111651217, 0.7171914530239104, 0, 5933, 3, 6, 10.27, 0.33]
  - [60, 3.4161655306373677, 0.7936650723015231, 0.6777687381620108, 0, 6038, 3, 6, 10.01, 0.1]
  - [61, 3.4161655306373677, 0.7531118990780322, 0.6992001673717819, 0, 6128, 4, 6, 10.3, 0.4]
  - [62, 3.4161655306373677, 0.769558753718768, 0.6974446080649767, 0, 6223, 3, 6, 10.22, 0.28]
  - [63, 3.4161655306373677, 0.7678803875597002, 0.6246069277183, 0, 6334, 4, 6, 10.25, 0.26]
  - [64, 3.4161655306373677, 0.9525328643180826, 0.6576959839164442, 0, 6423, 4, 6, 10.4, 0.43]
  - [65, 3.4161655306373677, 0.7107781492677361, 0.5830886415194734, 0, 6535, 4, 6, 10.25, 0.27]
  - [66, 3.4161655306373677, 0.8227876304557591, 0.6924355505364855, 0, 6617, 3, 6, 10.11, 0.12]
  - [67, 3.4161655306373677, 0.715665254236822, 0.6746901614174559, 0, 6736, 3, 6, 9.91, 0]
  - [68, 3.4161655306373677, 0.6385158434646138, 0.6468049927320644, 0, 6800, 3, 6, 10, 0]
  - [69, 3.4161655306373677, 0.7891292236866999, 0.6970529582137895, 0, 6900, 3, 6, 10, 0]
  - [70, 3.4161655306373677, 0.8895350369449094, 0.7124257103853092, 0, 7000, 2, 6, 10, 0]
  - [71, 3.4161655306373677, 0.7637868603727188, 0.6724040916651246, 0, 7100, 2, 6, 10, 0]
  - [72, 3.4161655306373677, 0.7369309736671944, 0.6316444457274308, 0, 7200, 2, 6, 10, 0]
  - [73, 3.4161655306373677, 0.9031496588259587, 0.6255300346950399, 0, 7300, 2, 6, 10, 0]
  - [74, 3.4161655306373677, 1.0230611725445728, 0.6643296904691276, 0, 7400, 3, 6, 10, 0]
  - [75, 3.4161655306373677, 0.7941964489382336, 0.6504706484930793, 0, 7500, 2, 6, 10, 0]
  - [76, 3.4161655306373677, 0.7379522925582009, 0.6628990700824792, 0, 7600, 2, 6, 10, 0]
  - [77, 3.4161655306373677, 0.7031155836146098, 0.6074840539657284, 0, 7700, 3, 6, 10, 0]
  - [78, 3.4161655306373677, 0.8011145052870187, 0.6453434135254789, 0, 7800, 3, 6, 10, 0]
  - [79, 3.4161655306373677, 0.8358611389063563, 0.6766445620133016, 0, 7900, 2, 6, 10, 0]
  - [80, 3.4161655306373677, 0.9396695212587207, 0.7204759344569747, 0, 8000, 3, 6, 10, 0]
  - [81, 3.4161655306373677, 0.749483443550023, 0.6124964394181386, 0, 8100, 2, 6, 10, 0]
  - [82, 3.4161655306373677, 0.7807028717948143, 0.6712466704497599, 0, 8200, 3, 6, 10, 0]
  - [83, 3.4161655306373677, 0.7910680160721897, 0.6974437084502362, 0, 8300, 3, 6, 10, 0]
  - [84, 3.4161655306373677, 0.8502549672289103, 0.6994155433940618, 0, 8458, 3, 6, 10, 0]
  - [85, 3.4161655306373677, 0.7196716004252335, 0.6638190359780285, 0, 8500, 3, 6, 10, 0]
  - [86, 3.4161655306373677, 0.8104194182428636, 0.6809190932863656, 0, 8600, 2, 6, 10, 0]
  - [87, 3.4161655306373677, 0.7257442312865058, 0.6921696747140393, 0, 8700, 3, 6, 10, 0]
  - [88, 3.4161655306373677, 0.7842421399057602, 0.6481506931278007, 0, 8800, 2, 6, 10.01, 0.01]
  - [89, 3.4161655306373677, 0.8671249933365082, 0.6463199856332766, 0, 8900, 2, 6, 10, 0]
  - [90, 3.4161655306373677, 0.9468329865615973, 0.7009377417022745, 0, 9000, 2, 6, 10, 0]
  - [91, 3.4161655306373677, 0.9780477158966232, 0.6928610309223814, 0, 9100, 2, 6, 10, 0]
  - [92, 3.4161655306373677, 0.911981791329481, 0.7732762989006831, 0, 9200, 1, 6, 10, 0]
  - [93, 3.4161655306373677, 0.8897752526542712, 0.6783834819835113, 0, 9300, 1, 6, 10, 0]
  - [94, 3.4161655306373677, 0.7412093941399358, 0.6717295956837313, 0, 9400, 2, 6, 10, 0]
  - [95, 3.4161655306373677, 0.8565919438511429, 0.6716554518225959, 0, 9500, 2, 6, 10, 0]
  - [96, 3.4161655306373677, 0.8168604944231865, 0.683379496913341, 0, 9600, 3, 6, 10, 0]
  - [97, 3.4161655306373677, 0.8665034800118299, 0.6743510398216779, 0, 9700, 2, 6, 10, 0]
  - [98, 3.4161655306373677, 0.9197095211173815, 0.6495944141552619, 0, 9800, 2, 6, 10, 0]
  - [99, 3.4161655306373677, 0.7157826077295867, 0.6260570743307327, 0, 9900, 2, 6, 10, 0]
# checksum 0386713b6f72cc25
