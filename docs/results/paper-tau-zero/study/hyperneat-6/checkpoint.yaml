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

rng: 11433593197018635237 15002783742331294932 5027704949701679599 11410375318380139201 15878547110132664078 6216142453965952113 1863085327692060379 5282988968521149851 6006450150392236624 10586189631897052638 2663688870094409425 17562133428969947520 1388990351160656737 4177411420553125121 16146799620784924670 17544283600829199863 5782440983880337418 214791424567026293 5262070584847191623 17549522974279085530 11805956531738203817 215950297229616759 2350436885709678560 9237816265981651287 6382982276129876283 6618922778152985624 9492765998836935152 14197809040658069549 6847369582988869372 10733083046978373250 17997939063206632785 10232962461812270989 8865097804750357313 10982771718935423246 12184815457295593166 4644941842920808465 11160823732260463205 16024747609995956680 3189221499948803295 14335267595887296140 6098188466994322471 7162293183974265 5026643802182041561 10052738077393887534 8514329152254712076 13616393781037606842 1297837381766017779 9982801029888511345 13749599348745465288 13833554497918927858 14093113222502187939 8387139356159392848 16600168908387281627 7251162080548494368 12131927335014326868 1508538920863808885 15420332665154543725 2586088808397853827 9775656973285361879 17517913234289690748 1941622028666749444 4510303695561136603 6378552948129314760 12735177840502821242 8862133999190002116 10057988856644259006 2840235446419518081 7425242652680813801 6288161838961734920 80560134963275336 16799358647454619032 17660094458675907640 7133829716332386062 9433926634109889311 1261673901008162211 5990256907089370537 10866254876057619162 9822110310324357758 12238258010954389260 161680234283777026 13160809235873658938 12041811498111370291 5441711931488946093 7531379310989238871 5232924677330060764 5079346931788318311 1081943746048778554 7372121851643418908 18186039340248228080 6278609249305183907 15989579678578839657 11066092410995205815 16522407509098178373 8976690901336148053 5198390871354270500 18411947671728589494 2179818025385675332 11052089904512622627 13781487465804135952 162462342912954674 2848706803224192157 1467657835538599657 11365858816280061502 4442820502388436927 3585729440286015924 625919051231056349 12590455213606378729 4955058832490119599 15704609193352840517 3659617849072789364 1634731111556543013 13410516924090644523 1647351133092580281 16039446397178359154 727372690312501255 13566691220093929984 7419853833710775034 15563532943843101634 16868561471174130013 18411842482302952288 8729299821624818687 13999485842972550008 12215753301983256149 3042850308308654405 7940741880024860389 7529657608713182098 1265137554738219855 8516999218728889761 7694247255521193404 17132357405026117188 7201561527399535907 8561201383386099738 5910584124254578579 2632554934170953708 597506900424544333 1472523660679092008 17191771100031353271 14665769253742863995 1660439000158962298 11638682413206224952 3409700449218511550 3673781196489290874 12258403450460076781 2137414250590632330 3726937187884690833 15944662884190018453 2855658910481200827 4167432128152676237 12926501497926195820 13734408360292633256 5376515814512995789 12653547200286148523 4414352556540707557 17667795741008002695 9831485301294690524 13361555941384154484 9007021047030869738 2070732100745266309 104409910760782871 2793036782292916701 1169600548301384022 6239864208228754201 13539154174633232404 17781214224108664686 2710884141899464881 10247152133226050249 1220197797243894247 12752135491994940434 3988063259480581359 1205578666034815628 200293099188231400 6492768947990824395 5657914513178242491 2173120491913535769 3100464412393674598 7968052225429069278 4638108623207283164 15604953675121554529 10509634069882761019 4254682917292346241 8785420071701474774 11334976471413525736 10024940353326340642 9292454326863654400 4161913149465679035 17687592218935701935 14965528385141808113 16728005870945325238 3704608198864962752 996478346044155288 16261780392763909788 9170130848522492832 9791863407455558981 5246536978681077686 15850169482061643825 15436960757730263019 13533869497378036715 8221839525441969137 7469792566047216737 10399457545968343426 9641481253849960632 7444422143845862363 14121551189220717161 8230891524977774363 8713924357370531645 1565090302271959303 8601703009977393040 2649987272734279960 5305084693193110659 16027061220384748126 12836332332027039788 15812448722026708105 1186874996932768742 10898916137108011796 7502924567990271419 8525838678707824018 15564848150144923121 8717204035422507242 6076192645980958764 3815810990740883857 8262449765465790685 10601836173117544616 17264177099800661076 17205781784455110262 14129764591913619674 3820310312502313999 7236252840858804220 6360674882196109991 1005039592398873477 15025629035182570985 8695342903895667737 3616153749901797614 17479368733470730817 9506594637253485241 16575429603261982725 3176700486774524729 6984275138238364692 15904564322191081835 15208344815668455714 313197200684785350 15715488768194411737 17678583130608076462 835872170105398911 18197621603350020897 9823441081604999341 108806989441166596 12132657435794910653 11890673612824822389 9020598821275942231 1442636120237394952 17151484360003435275 14536440022891107976 1910496254810670554 17541725116203104396 2703087486893027975 12525190475192346203 12159100218112563173 344097286513761207 17294331822928723117 783058283192362319 2725245092984706393 11718402949526529280 9844362090289498961 9047546026270870085 2561823560840193300 6619663860279954508 4129401831506930207 5161251156659838429 10810860560507019341 4176511349035889555 12347717060095132171 14567474826246215563 11353861809060945646 16115825963541783231 2784237220381125717 17250724522245601022 6533056515677640593 4836340174786805293 432136063330485734 7315788874099221616 9082272732387445416 4370180890830882951 14552237731343108991 6943522610003843774 4816812748899052209 14726210910381310707 4669912955850423299 4616403307341684330 15856534680938206170 1099287615574953301 3690169834451386519 478053703148198889 10188005858069141150 2304685517824002860 1650567300575923305 15718402555386927034 914417241299624158 17479041676517310444 12087147118958473252 11183157541411833968 15028349477333392289 9497337362116792302 15163340680659121670 3794934163135221607 9761749256801094149 3946866504709410852 13735245047251727532 4035015038544554302 9318060609791341700 4408636952119287235 10402391951963291384 2230857690834229615 107
next_genome_id: 10100
next_species_id: 40
threshold: 6
innovations:
  next_node: 14
  next_innovation: 25
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 9, 14], [1, 11, 24], [1, 13, 22], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 10, 16], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19], [11, 12, 20], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 5, 11], [1, 5, 13], [1, 6, 9], [2, 5, 8], [2, 6, 10], [4, 5, 7], [11, 5, 12]]
genomes:
  - id: 10000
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9791810813883006, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8978012932495241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1305841851493432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.294690237711711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13001571692610958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8731568464123636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.017743764521366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2023341988338498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.759833348111795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26986469941948044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8344025744323675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5786553506363323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08811955611003308, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1469223162640565, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.25264000310910917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1981134290384343, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.2378167228515773, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.3642219696919802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.269285488235092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.921382648139489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.431306083835088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1288476553731384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5772471531083905, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.4032952867719342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10100107787129886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43325001993589896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234339655903149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5535663392605206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5838945682471065, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.515023681017038, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.6689667947785578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24132763313582006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.108186423766591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41067916495354906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14440578138890303, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.4534620174870019, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4285963371588244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8524689394601344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7233085507032415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8979971970013199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.023909492443542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.271869414923668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.6326030268462771, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26986469941948044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2323978106334772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.876390806795324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5786553506363323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08811955611003308, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9537748514416944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15711574536835193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.722712198336572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954041580006964, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8152226317811742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.238982307780897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408646423897468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04683211212912934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.070596200671046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1179578417246945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.9143598887416715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8182460814835536, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1399963924990242, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22590320457380222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9589096189801807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.472475017220204, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7165416883001214, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.250784748594886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5659388719161786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6291534840658966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.346404834661143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6200674891149262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.294196142900966, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9791810813883006, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13625711573082167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0982267256471523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10288226420516344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.314987049769871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9779775168882829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.294690237711711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.349130623201403, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5191085081600832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13625711573082167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15711574536835193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.122445027578401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48926873815245564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0865771635480594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23105893695885021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2539258580043158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.456113044637992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.037019327311959005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.506167801376805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.235801699166615, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08811955611003308, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408646423897468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8344025744323675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.810080313831862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.9143598887416715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3949235790992979, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7476624924335417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.047254637339987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6354719052287832, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.1391718814862895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7165416883001214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13625711573082167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0600017232657497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.533529923711598, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.122563716599901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.738920065239392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3642219696919802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13625711573082167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.269285488235092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.437006047580541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6318194944312409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4959586692863733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4285963371588244, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.6754526042838032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44109160946383785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.064097954515131, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4750694452159208, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4068073906968659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22030401693654086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6054287780958834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1981134290384343, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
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
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.591410814131929, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06175962945816443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4923826211446224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5786553506363323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.031180672205438187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08811955611003308, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2822519982182261, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6628580386779175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026186782574088407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 10024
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
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22590320457380222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1305841851493432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8061316660436342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7790881078974081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026186782574088407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0161986576095512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.048352983060888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.802754669950847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4965532233711739, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8463939400596716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27548436032195645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.542994998771204, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.9357129173958783, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5639945853278053, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.3225145626814693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7494320081907098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7233085507032415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.470105647118746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3345532812951022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8524689394601344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7233085507032415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.112540886527699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12784012989866791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -1.0763481422087873, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.4763119551573253, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2530248646902642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7501959148522581, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.440383218854715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.676841443944496, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9791810813883006, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.900526418711442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8978012932495241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1305841851493432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44448758767656893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7476624924335417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16157592162386164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.017743764521366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.395305005611412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7957862073843588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4741249060596082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26986469941948044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.627374664237345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.008213505611445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0267184125622009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5738863064521245, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8550832956127693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43430340342322865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24132763313582006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5949659308249768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3766197835277578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27405736427977945, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.3343218824881744, enabled: true}
  - id: 10034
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8344025744323675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.524323460320792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7896417151744939, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10660362770102332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1230000589185154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.29459183259878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8513475937188824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9533438702395858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30275683649119156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1726241992677613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.838309971520349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16578634138090942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1200989801594252, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7254941508074345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4526667754162008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09511324344144986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35227091587305326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9027981480759548, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9293551934135811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7582791127332458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10448781935727858, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7105831141859229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.429061294244826, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0528174912325812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.67076917828286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.89720817356106, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10045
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
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.20035427749764168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9995480010278448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.809262800710161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.030240927090406933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.716987583061384, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4946492779189233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5538624671472206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.967803401144875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1830480908812233, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.38048150511683887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.28300773553687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7307697690895543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5404017723682246, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1030317960477105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5310422930170842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32105054528767685, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2189380449836094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29722999917731757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.481309151774385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.250361294045892, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.2504040934149222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0754974793960899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3888938653545488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1324585665353102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04834044407406532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23770499792605046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.857601175427055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16753260025748562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0241285158212357, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3139909331733508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10053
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
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2037162875978193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06300845548230827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9490466035893212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1339002182577116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5460416172723059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9865972719165936, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6885357831858612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.665026666600359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3152539096582937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16578634138090942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09106966159019832, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3861064674198626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9567434816402355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.582058343175836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15481355978294084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.804815159112988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40516512935549864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4133159634033556, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0950327529480985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04812188140381385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6254428630883222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03736669243927537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09707328449329411, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1557036715252633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05375729606141372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.99082989033261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7771544915097389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0531115262325623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32011139221457874, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.697917693710187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1604156276079045, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9494990660533532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.166575704266254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47734557827705115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3830197429526887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.18323436718072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31618588759637195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4242225455461216, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.347867747029178, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0832963754497054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42255920614933007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16578634138090942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4617975023395404, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5753299438609527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09311778430159101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2149893238517393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.900750282181262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3851416002624533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3948160614777468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.997535668408983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.185231752984829, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.241986967733563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9600190809869679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7076906906634479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10437659271105026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19653257469584495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16578634138090942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3473820472906578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.315623420563463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.647530699414215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9451813488120484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6737856350943985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44852957791820036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06967546322045048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8285873497690837, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6242532701051263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5914194723359736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6162572402562714, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5718946718668239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.953184336994874, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0366455938649684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865524491739206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.60886850476304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2829379189461427, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1437241836500604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23210951104621402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7702067311038134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5475676407472843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.324598011344399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7308937023100345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8582482189231272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2061294810828955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.536979632225887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.22735025562474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8454773883875732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17227680629618977, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7837899153583052, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7519269893886245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5225886034039205, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8582482189231272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2061294810828955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.614601701401443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3956557417898927, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.105670182661667, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.907163482250725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.849117904492914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3620078863416683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.098229534397639, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.7314210926877642, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.536979632225887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0722264308289995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.960576593959597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19997053156162548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849694521136856, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.7314210926877642, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5588690883070946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8582482189231272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9800124762398944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2061294810828955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849694521136856, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5643307980063175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03827761346871619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.659051949218838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.733231543142924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.7314210926877642, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8820892931832804, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4814432992793316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.104668823789211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6020095978095181, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849694521136856, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.7314210926877642, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.536979632225887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 7.189078573697351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14379936879538047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6926280231745219, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16865061397001765, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6215459286936675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.221727283547608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7564603276384139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2847258155579949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.792167585153258, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4640458302395793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849694521136856, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -1.332583404963453, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.2041734278846703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8937295413892251, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6939145968794516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44197401665446623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09696930746639121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0790522769294841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.3165398868333439, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6120659434039872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1929030259711666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9075199808578528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2613427624054498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.1827845563206527, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8177226530780608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.54590778965533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6017002883846938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4187275877922323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6327673436967731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6723286173845358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5248189320333072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7778924250431405, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9573907249820975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2867822553133994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10036, 10045, 10050, 10070, 10072, 10080, 10081, 10082, 10083, 10084, 10085, 10090, 10091, 10093, 10094, 10095, 10097, 10098, 10099]
    representative:
      id: 9903
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3039394190362685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.705098928455582, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.4112013218797115, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 28
    best_fitness: 10
    last_improved: 83
    created: 83
    members: [10013, 10035, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10046, 10047, 10048, 10049, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10071, 10073, 10074, 10075, 10076, 10077, 10078, 10079]
    representative:
      id: 9993
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2234497614038985, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2669423053018163, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.20699857738130184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 36
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10086, 10087, 10088, 10089, 10092]
    representative:
      id: 9969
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
        - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
        - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7454142840344079, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1673593601212553, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -7.7904830332980595, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.23192583732683236, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10096]
    representative:
      id: 9933
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.689706138580927, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 6.3743208364288915, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5185630942834654, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2594242066855736, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 252
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9947168156894277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0075856664444292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04490378963169239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5208462282604218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0665934125135734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45789457124705757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0027720879469397275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5111021445096802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41795237733059293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8700899332144405, enabled: true}
history:
  - [0, 2.633801538360789, 0.06898632439783378, 0.36452674348898756, 0, 41, 1, 6, 10, 0]
  - [1, 6.900099903755903, 0.24976891927229466, 1.0133487033263269, 0, 156, 1, 6, 10, 0]
  - [2, 10, 0.4056335791076993, 1.3252863755169129, 0, 252, 1, 6, 10, 0]
  - [3, 10, 0.8417525854868709, 1.6967216176250324, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.4385150573250984, 2.1392443041023643, 0, 400, 1, 6, 10, 0]
  - [5, 10, 2.058438077704728, 2.841065053955103, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.1396879105730533, 2.7743504515525212, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.018103819213813, 3.0566842738288935, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.305465148068609, 2.9725051883335487, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.5980778569812792, 3.050406707352848, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.3052890456654773, 3.2852570334821376, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.779937203585984, 3.3390177586089953, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 10, 2.0130313634085493, 2.869729960998531, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 10, 2.553332115237888, 3.3716973053195844, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.7824566201969243, 3.4693637382171745, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 3.03515833144623, 3.5119129337751698, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.555510158021744, 3.087240565583592, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 10, 2.8713306854381218, 3.3861238951727364, 0, 1700, 1, 6, 10.09, 0.09]
  - [18, 10, 2.383306131094171, 2.9186170006486005, 0, 1800, 1, 6, 9.96, 0.01]
  - [19, 10, 2.506787811347543, 3.219464153685675, 0, 1900, 1, 6, 9.91, 0]
  - [20, 10, 2.3735470099467393, 3.2497650024842226, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.3749175349974805, 3.122451329686916, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.3739088532003256, 2.8059525666335694, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.350418736836183, 3.0056204149342274, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.8767414038423906, 3.49401341724258, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 3.51066650587651, 3.742500216835873, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.8688722421638095, 3.2031327093986794, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.6551058602514552, 3.35049575518544, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 3.3298300676390284, 3.75467454647098, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 3.4162545347193105, 3.7046265685884885, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 3.0485194486424416, 3.586925237676002, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 3.604505358374116, 4.021854090459104, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 3.5664505641102524, 3.643512216153454, 0, 3200, 1, 6, 10.02, 0.02]
  - [33, 10, 3.604879218682508, 3.8734303007199378, 0, 3300, 2, 6, 10.07, 0.06]
  - [34, 10, 4.1244322009155745, 3.8700223763350037, 0, 3400, 1, 6, 10.09, 0.11]
  - [35, 10, 3.883774082148224, 3.8098361258326086, 0, 3500, 1, 6, 10.09, 0.17]
  - [36, 10, 4.387559069710782, 4.210030536323767, 0, 3600, 2, 6, 10.22, 0.29]
  - [37, 10, 3.9792646988731057, 4.220672779276645, 0, 3700, 3, 6, 10.25, 0.26]
  - [38, 10, 3.3160836352054512, 3.8116728174544803, 0, 3800, 3, 6, 10.37, 0.31]
  - [39, 10, 3.825976456888638, 3.995288453591522, 0, 3900, 4, 6, 10.65, 0.49]
  - [40, 10, 3.732311822943929, 3.7572476820877716, 0, 4000, 4, 6, 11.45, 0.89]
  - [41, 10, 2.71025410986159, 2.9445532346459515, 0, 4100, 3, 6, 11.68, 0.94]
  - [42, 10, 3.268397841846465, 3.537609730585068, 0, 4200, 1, 6, 11.19, 0.91]
  - [43, 10, 3.913208159329437, 4.039686936402696, 0, 4300, 5, 6, 10.92, 0.8]
  - [44, 10, 3.802864528339521, 4.105518014881938, 0, 4400, 2, 6, 10.75, 0.66]
  - [45, 10, 4.292131566041531, 4.198948876879859, 0, 4500, 2, 6, 10.93, 0.74]
  - [46, 10, 4.160131709739562, 4.340935442846134, 0, 4600, 3, 6, 10.82, 0.72]
  - [47, 10, 3.57225895318139, 4.052854196282891, 0, 4700, 2, 6, 10.65, 0.65]
  - [48, 10, 4.016822392047455, 4.324579715669212, 0, 4800, 3, 6, 10.73, 0.69]
  - [49, 10, 3.5058478939622897, 4.233066327044651, 0, 4900, 3, 6, 10.92, 0.74]
  - [50, 10, 4.239914869050527, 4.212555056101552, 0, 5000, 2, 6, 10.84, 0.73]
  - [51, 10, 3.789904350806867, 4.278264170371806, 0, 5100, 3, 6, 10.48, 0.59]
  - [52, 10, 3.6504862595708905, 4.022271210291105, 0, 5200, 3, 6, 10.4, 0.53]
  - [53, 10, 3.998632740866549, 4.073333794800856, 0, 5300, 4, 6, 10.81, 0.78]
  - [54, 10, 3.844967606791461, 4.046242296708829, 0, 5400, 2, 6, 10.6, 0.63]
  - [55, 10, 4.107746225640699, 4.353446080602398, 0, 5500, 2, 6, 10.38, 0.55]
  - [56, 10, 5.392292384801865, 4.379682150112442, 0, 5600, 3, 6, 9.49, 0.11]
  - [57, 10, 4.64294456749488, 4.479943015560193, 0, 5700, 1, 6, 10.1, 0.37]
  - [58, 10, 4.79593747772248, 4.59034390057008, 0, 5800, 2, 6, 9.62, 0.14]
  - [59, 10, 4.856079357354562, 4.546672568862272, 0, 5900, 3, 6, 9.5, 0.1]
  - [60, 10, 4.272543179841382, 4.366285884598508, 0, 6000, 2, 6, 9.29, 0.07]
  - [61, 10, 5.821456540541112, 4.362645762625808, 0, 6100, 1, 6, 9.36, 0.06]
  - [62, 10, 4.682069651785067, 4.741675640486655, 0, 6200, 2, 6, 9.58, 0.15]
  - [63, 10, 5.173155573305547, 4.600574180258495, 0, 6300, 1, 6, 10.27, 0.49]
  - [64, 10, 4.5006107765832075, 4.5509478163839585, 0, 6400, 2, 6, 10.19, 0.48]
  - [65, 10, 5.824889012502399, 4.563345638756603, 0, 6500, 2, 6, 9.45, 0.17]
  - [66, 10, 4.565259671891849, 4.289826044981292, 0, 6600, 1, 6, 9.59, 0.19]
  - [67, 10, 5.824046164209135, 4.329534633911091, 0, 6700, 2, 6, 9.35, 0.08]
  - [68, 10, 4.964101162915287, 4.435971211699227, 0, 6800, 2, 6, 9.44, 0.12]
  - [69, 10, 5.7182872764579304, 4.518958564532025, 0, 6900, 3, 6, 9.63, 0.22]
  - [70, 10, 5.38224633243999, 4.689159252552958, 0, 7000, 1, 6, 9.44, 0.14]
  - [71, 10, 5.3454532852231775, 4.454227316436171, 0, 7100, 1, 6, 9.72, 0.23]
  - [72, 10, 5.208060520910683, 4.654177464276925, 0, 7200, 1, 6, 9.9, 0.29]
  - [73, 10, 4.657203525211392, 4.565037895187549, 0, 7300, 2, 6, 9.91, 0.23]
  - [74, 10, 4.6318718425986996, 4.637009669855192, 0, 7400, 2, 6, 10.89, 0.55]
  - [75, 10, 4.826165054077406, 4.544303789502238, 0, 7500, 4, 6, 10.11, 0.2]
  - [76, 10, 4.460927622726112, 4.467358940271564, 0, 7600, 3, 6, 9.59, 0.07]
  - [77, 10, 5.030050508867237, 4.3536256800345905, 0, 7700, 3, 6, 9.82, 0.22]
  - [78, 10, 5.488881797161849, 4.343706350780263, 0, 7800, 3, 6, 9.92, 0.28]
  - [79, 10, 4.250853805200447, 4.3277130171999065, 0, 7900, 3, 6, 9.79, 0.24]
  - [80, 10, 4.823288890302588, 4.303138155250587, 0, 8000, 2, 6, 9.57, 0.13]
  - [81, 10, 4.400264609851605, 4.442165348785611, 0, 8100, 2, 6, 9.82, 0.07]
  - [82, 10, 5.394299812380133, 4.632357790379945, 0, 8200, 2, 6, 9.86, 0.1]
  - [83, 10, 4.929775705063326, 4.460355337537498, 0, 8300, 2, 6, 10.02, 0.29]
  - [84, 10, 4.95209046139653, 4.627752636703596, 0, 8400, 3, 6, 10.34, 0.57]
  - [85, 10, 4.602925670232295, 4.089979372840256, 0, 8500, 2, 6, 9.79, 0.35]
  - [86, 10, 4.142601597533128, 4.42356779337535, 0, 8600, 3, 6, 9.93, 0.37]
  - [87, 10, 4.403266594565858, 4.546295958153715, 0, 8700, 3, 6, 9.97, 0.36]
  - [88, 10, 4.169347291302669, 4.612731792720681, 0, 8800, 4, 6, 9.89, 0.36]
  - [89, 10, 4.397814114848434, 4.533583785188745, 0, 8900, 3, 6, 9.53, 0.17]
  - [90, 10, 6.010797663785889, 4.6202945622616935, 0, 9000, 4, 6, 9.21, 0.07]
  - [91, 10, 4.380701312798814, 4.434329935581196, 0, 9100, 2, 6, 10.35, 0.64]
  - [92, 10, 4.292332297644902, 4.385504453748013, 0, 9200, 3, 6, 10.17, 0.47]
  - [93, 10, 4.852707758822915, 4.701269889037799, 0, 9300, 3, 6, 9.84, 0.38]
  - [94, 10, 5.614413802198842, 4.683840865758616, 0, 9400, 3, 6, 9.65, 0.29]
  - [95, 10, 5.19300171609489, 4.67357665926387, 0, 9500, 2, 6, 9.6, 0.23]
  - [96, 10, 4.930912751273339, 4.5119472970985415, 0, 9600, 3, 6, 10.21, 0.46]
  - [97, 10, 6.15327395708098, 4.523485184410884, 0, 9700, 3, 6, 10, 0.17]
  - [98, 10, 4.5685014211935275, 4.545684686705212, 0, 9800, 4, 6, 10.09, 0.31]
  - [99, 10, 4.9537884304055355, 4.581992002572928, 0, 9900, 6, 6, 9.74, 0.18]
# checksum fnv1a64 73833c5c5404e07f
